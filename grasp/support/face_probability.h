// Which hull faces an object can rest on, and how likely it ends on each: the quasi-static
// solid-angle model (docs/support-poses.md). An object dropped in a uniformly random orientation
// first lands on the face hit by the ray from its COM along gravity, so a face starts with its
// solid angle seen from the COM; an unstable face tips over its edge nearest the COM's projection
// onto the neighbouring face, and hands its share on until a stable face is reached.
#pragma once

#include <vector>

#include "core/common/math.h"
#include "grasp/support/hull_faces.h"

namespace graspsim {

struct FaceAnalysis {
  double height = 0;       // [m] distance from the COM to the face plane (COM height resting on it)
  double margin = 0;       // [m] signed distance from the COM's projection to the polygon's edges, > 0 inside
  double solid_angle = 0;  // [sr] subtended at the COM by the face's hull triangles; the faces' sum is 4π
  bool stable = false;     // margin > the stability threshold
  int tips_to = -1;        // unstable faces: the face it tips onto
  int rests_on = -1;       // the stable face it ends on (itself when stable; −1 if the chain broke)
  double probability = 0;  // stable faces: share of all orientations ending here (sum 1); else 0
};

// `points` are the points the faces were built from (their indices are the faces' vertices and
// triangles). Faces with margin <= min_margin count as unstable. Requires the COM strictly inside
// the hull.
std::vector<FaceAnalysis> analyseFaces(const std::vector<HullFace>& faces, const std::vector<Vec3>& points,
                                       const Vec3& com, double min_margin);

// Solid angle [sr] of a convex polygon seen from `eye` (Van Oosterom & Strackee's triangle formula
// over a fan), positive.
double solidAngle(const std::vector<Vec3>& polygon, const Vec3& eye);

}  // namespace graspsim
