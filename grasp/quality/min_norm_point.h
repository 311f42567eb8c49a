// Distance from the origin to the convex hull of a point set, in any dimension and for flat sets
// too: Wolfe's minimum-norm-point algorithm (P. Wolfe, "Finding the nearest point in a polytope",
// Math. Programming 11, 1976). Used where a hull has no interior or the origin lies outside it.
#pragma once

#include "core/common/math.h"

namespace graspsim {

struct NearestPoint {
  VecX point;             // the point of the hull nearest to the origin
  double distance = 0;    // its norm; 0 when the origin is in the hull
  bool converged = true;  // false: iteration limit reached, `distance` is an upper bound
};

// Nearest point of conv(columns of points) to the origin. Requires at least one column.
NearestPoint nearestPointToOrigin(const MatX& points);

}  // namespace graspsim
