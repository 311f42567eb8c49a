#include "grasp/quality/wrench_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "grasp/quality/friction_cone.h"
#include "grasp/quality/min_norm_point.h"
#include "grasp/quality/wrench_hull.h"

namespace graspsim {

namespace {

bool finite(const Vec3& v) { return v.allFinite(); }

void checkInputs(const std::vector<GraspContact>& contacts, const Vec3& com, const QualityOptions& options) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("evaluateGrasp: " + what); };
  if (options.edges < 3 || options.edges > 64) fail("edges must be in 3..64, got " + std::to_string(options.edges));
  if (!(options.rho > 0) || !std::isfinite(options.rho)) fail("rho must be finite and > 0");
  if (!finite(com)) fail("com must be finite");
  if (!(options.merge_tolerance >= 0 && options.merge_tolerance <= 1e-2))
    fail("merge_tolerance must be in 0..0.01");
  for (size_t i = 0; i < contacts.size(); ++i) {
    const std::string at = "contacts[" + std::to_string(i) + "]";
    if (!finite(contacts[i].p)) fail(at + ".p must be finite");
    if (!finite(contacts[i].n) || contacts[i].n.norm() < 1e-12) fail(at + ".n must be finite and non-zero");
    if (!(contacts[i].mu >= 0) || !std::isfinite(contacts[i].mu)) fail(at + ".mu must be finite and >= 0");
  }
}

}  // namespace

MatX primitiveWrenches(const std::vector<GraspContact>& contacts, const Vec3& com, const QualityOptions& options) {
  const int m = options.edges;
  MatX W(6, static_cast<Eigen::Index>(contacts.size()) * m);
  for (size_t i = 0; i < contacts.size(); ++i) {
    const GraspContact& c = contacts[i];
    const Vec3 r = c.p - com;
    const auto edges = frictionConeEdges(c.n.normalized(), c.mu, m);
    for (int k = 0; k < m; ++k) {
      const Eigen::Index col = static_cast<Eigen::Index>(i) * m + k;
      W.col(col).head<3>() = edges[k];
      W.col(col).tail<3>() = r.cross(edges[k]) / options.rho;
    }
  }
  return W;
}

GraspQuality evaluateGrasp(const std::vector<GraspContact>& contacts, const Vec3& com, const QualityOptions& options) {
  checkInputs(contacts, com, options);
  GraspQuality q;
  if (contacts.empty()) {
    q.note = "no contacts";
    return q;
  }
  const MatX W = primitiveWrenches(contacts, com, options);
  q.wrenches = static_cast<int>(W.cols());
  q.f = wrenchHull(W.topRows(3), options.merge_tolerance).depth;
  q.t = wrenchHull(W.bottomRows(3), options.merge_tolerance).depth;

  const WrenchHull wrench_hull = wrenchHull(W, options.merge_tolerance);
  const ConvexHull& hull = wrench_hull.hull;
  q.rank = std::max(hull.affine_dim, 0);
  if (hull.ok()) q.volume = hull.volume;
  if (wrench_hull.depth > 0) {
    q.force_closure = true;
    q.epsilon = wrench_hull.depth;
    return q;
  }
  // No interior around the origin: report how far outside it is (0 if on the hull).
  q.epsilon = -nearestPointToOrigin(wrench_hull.points).distance;
  if (q.epsilon == 0) q.epsilon = 0;  // no "-0" in the JSON
  if (hull.ok())
    q.note = q.epsilon < 0 ? "origin outside the wrench hull" : "origin on the wrench hull's boundary";
  else if (hull.status == ConvexHull::Status::Degenerate)
    q.note = "wrench set spans " + std::to_string(q.rank) + " of 6 dimensions (no interior)";
  else
    q.note = "wrench hull is numerically flat (" + hull.message + ")";
  return q;
}

}  // namespace graspsim
