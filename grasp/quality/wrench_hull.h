// Convex hulls of primitive-wrench sets (6D) and of their force or torque halves (3D), made
// robust for contact sets as simulations and tactile arrays produce them: patches of
// near-duplicate contacts, and several contacts of one finger pad sharing a normal, which makes
// many wrenches coplanar. docs/quality.md ("Near-duplicates and degeneracies") explains the
// tolerances.
#pragma once

#include "core/common/math.h"
#include "grasp/quality/convex_hull.h"

namespace graspsim {

// Default merge tolerance, relative to the largest wrench norm: points closer than this are one
// point. Five orders of magnitude above the separations at which Qhull starts to fail (~1e-11),
// far below anything a contact resolves (at ρ = 5 cm: 50 nm of position or 1 µrad of normal).
constexpr double kDefaultMergeTolerance = 1e-6;

// The columns of `points`, sorted lexicographically, keeping a column only when it is farther
// than `tolerance` (Euclidean) from every column kept before it. Every input column then lies
// within `tolerance` of a kept one, so conv(kept) ⊆ conv(points) ⊆ conv(kept) + tolerance·ball.
// The result depends only on the multiset of columns, not on their order.
MatX mergeNearDuplicates(const MatX& points, double tolerance);

struct WrenchHull {
  MatX points;      // the merged points (mergeNearDuplicates); hull vertex ids refer to these
  ConvexHull hull;  // of `points`: PreMerge, or Joggle where Qhull refuses that
  double scale = 1; // largest norm of the input points (1 for none)
  // Radius of the largest ball about the origin inside conv(points) when the origin is strictly
  // inside (deeper than 1e-9·scale, and than a joggled hull's uncertainty); 0 otherwise.
  double depth = 0;
};

// Hull of the columns of `points` (dim × n) after merging points within
// merge_tolerance × (largest column norm). The set counts as flat (Degenerate, no Qhull) when a
// singular value of the centred points is below max(1e-9, merge_tolerance) of the largest.
// Throws std::invalid_argument for a negative tolerance.
WrenchHull wrenchHull(const MatX& points, double merge_tolerance = kDefaultMergeTolerance);

}  // namespace graspsim
