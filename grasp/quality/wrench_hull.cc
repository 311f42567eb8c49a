#include "grasp/quality/wrench_hull.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace graspsim {

namespace {

// "Strictly inside" means deeper than this fraction of the wrench set's size: below it, round-off
// could decide the answer.
constexpr double kInsideTolerance = 1e-9;

// Singular values below this fraction of the largest count as zero when measuring the dimension
// (raised to the merge tolerance when that is larger, see wrenchHull).
constexpr double kRankTolerance = 1e-9;

double columnScale(const MatX& points) {
  return points.cols() ? std::max(points.colwise().norm().maxCoeff(), 1e-300) : 1.0;
}

// Smallest facet distance when the origin is certainly strictly inside, else 0 (also for flat or
// failed hulls). A joggled hull's facets are off by up to joggle·√dim, so only a depth beyond that
// proves the origin is inside the unjoggled points' hull.
double insideDepth(const ConvexHull& hull, double scale) {
  if (!hull.ok()) return 0;
  double depth = std::numeric_limits<double>::infinity();
  for (const auto& facet : hull.facets) depth = std::min(depth, -facet.offset);
  const double uncertainty = hull.joggle * std::sqrt(static_cast<double>(hull.dim));
  return depth > kInsideTolerance * scale + uncertainty ? depth : 0;
}

// Column indices of `points` in lexicographic order of the columns.
std::vector<Eigen::Index> lexicographicOrder(const MatX& points) {
  std::vector<Eigen::Index> order(static_cast<size_t>(points.cols()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  const Eigen::Index rows = points.rows();
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    const double* pa = points.col(a).data();
    const double* pb = points.col(b).data();
    return std::lexicographical_compare(pa, pa + rows, pb, pb + rows);
  });
  return order;
}

}  // namespace

MatX mergeNearDuplicates(const MatX& points, double tolerance) {
  if (!(tolerance >= 0)) throw std::invalid_argument("mergeNearDuplicates: tolerance must be >= 0");
  const double tol2 = tolerance * tolerance;
  std::vector<Eigen::Index> kept;
  // Columns come sorted by their first coordinate, so only kept columns from `window` on can be
  // within `tolerance`: the earlier ones are already too far along that coordinate alone.
  size_t window = 0;
  for (const Eigen::Index i : lexicographicOrder(points)) {
    const double lead = points(0, i);
    while (window < kept.size() && points(0, kept[window]) < lead - tolerance) ++window;
    bool near = false;
    for (size_t k = window; k < kept.size() && !near; ++k) near = (points.col(kept[k]) - points.col(i)).squaredNorm() <= tol2;
    if (!near) kept.push_back(i);
  }
  MatX out(points.rows(), static_cast<Eigen::Index>(kept.size()));
  for (size_t k = 0; k < kept.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = points.col(kept[k]);
  return out;
}

WrenchHull wrenchHull(const MatX& points, double merge_tolerance) {
  WrenchHull w;
  w.scale = columnScale(points);
  w.points = mergeNearDuplicates(points, merge_tolerance * w.scale);
  // Points closer than the merge tolerance are one point, so a set thinner than that (relative to
  // its extent) is flat: otherwise the merged representatives of a flat set's patches, a tolerance
  // apart, would give it a sliver of interior.
  const double rank_tolerance = std::max(kRankTolerance, merge_tolerance);
  // Contacts sharing a normal give coplanar wrenches, which Qhull's default ("Qx" in 6D) refuses:
  // merge coplanar facets as they appear; joggle only when even that fails.
  w.hull = convexHull(w.points, rank_tolerance, HullPrecision::PreMerge);
  if (w.hull.status == ConvexHull::Status::Failed) {
    ConvexHull joggled = convexHull(w.points, rank_tolerance, HullPrecision::Joggle);
    if (joggled.ok()) w.hull = std::move(joggled);  // else the first refusal's message stays
  }
  w.depth = insideDepth(w.hull, w.scale);
  return w;
}

}  // namespace graspsim
