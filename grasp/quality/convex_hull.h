// Convex hulls of point sets in 2…8 dimensions, for the wrench spaces (6D, 3D) and the support
// poses (3D). grasp's only door to Qhull (core/mesh/convex_decomposition.cc only asks it for a
// mesh hull's volume): its messages never reach stdout/stderr, its errors never
// escape as crashes, and lower-dimensional inputs are detected before Qhull sees them.
#pragma once

#include <string>
#include <vector>

#include "core/common/math.h"

namespace graspsim {

// A hull facet: the hull lies where normal·x + offset <= 0 (normal unit, outward), so a point
// strictly inside has negative value on every facet and -offset is the origin's distance to the
// facet plane when the origin is inside.
struct HullFacet {
  VecX normal;
  double offset = 0;
  std::vector<int> vertices;  // input point indices (a simplex unless HullPrecision::PreMerge)
};

// How Qhull resolves facets that round-off makes (nearly) coplanar. See docs/quality.md.
enum class HullPrecision {
  // Qhull's defaults: merge only what is exactly coplanar within round-off while building ("Qx"
  // from 5 dimensions up), triangulated ("Qt"). Fast and exact for points in general position;
  // refuses sets with many coplanar subsets in 5D and up (Qhull error QH6271, "dupridge").
  Default,
  // Merge facets coplanar within round-off as soon as they appear ("C-0" in every dimension),
  // untriangulated. Handles the coplanar subsets of contact patches; facet planes stay exact to
  // round-off.
  PreMerge,
  // Joggle the input ("QJ"): every coordinate moves by up to `ConvexHull::joggle` at random, so
  // no facets are coplanar. Qhull's random generator starts from its fixed default seed in its
  // own state, so the same points give the same hull, bit for bit. Facets are those of the
  // joggled points: their offsets are within joggle·√dim of the true ones.
  Joggle,
};

struct ConvexHull {
  enum class Status {
    Ok,          // full-dimensional hull, facets and volume valid
    Degenerate,  // the points span fewer than `dim` dimensions (or too few points): no facets
    Failed,      // Qhull refused a numerically near-flat input: treat as degenerate
  };
  Status status = Status::Degenerate;
  int dim = 0;              // ambient dimension
  int affine_dim = -1;      // dimension of the points' affine hull (-1: no points)
  std::vector<HullFacet> facets;
  double volume = 0;        // dim-dimensional volume (0 unless Ok)
  double joggle = 0;        // largest move of a coordinate (HullPrecision::Joggle), else 0
  std::string message;      // why not Ok (first line of Qhull's message when Failed)
  bool ok() const { return status == Status::Ok; }
};

// Dimension of the affine hull of the columns of `points` (dim × n): singular values of the
// centred points above rel_tol × the largest count. -1 for no points, 0 for coincident ones.
int affineDimension(const MatX& points, double rel_tol = 1e-9);

// Convex hull of the columns of `points` (dim × n, 2 <= dim <= 8). Sets whose
// affineDimension(points, rank_tolerance) is below dim are Degenerate without asking Qhull;
// rank_tolerance = 0 leaves even exactly flat sets to Qhull, which then reports Failed.
ConvexHull convexHull(const MatX& points, double rank_tolerance = 1e-9,
                      HullPrecision precision = HullPrecision::Default);

}  // namespace graspsim
