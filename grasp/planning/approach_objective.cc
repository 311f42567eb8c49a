#include "grasp/planning/approach_objective.h"

#include <algorithm>
#include <cmath>

namespace graspsim {

ObjectiveResult evaluateApproach(const Contour2D& section, const std::vector<FingerPath>& paths,
                                 const ObjectiveWeights& w) {
  ObjectiveResult r;
  const Vec2 c = section.centroid();
  const double rho = std::sqrt(section.area() / kPi);
  Vec2 sum_d = Vec2::Zero();
  double torque = 0, s_min = 1e300, s_max = -1e300;
  for (size_t i = 0; i < paths.size(); ++i) {
    const FingerPath& p = paths[i];
    if (section.contains(p.open_point)) {
      r.invalid_reason = "finger " + std::to_string(i + 1) + " starts inside the object's region";
      return r;
    }
    const auto hit = firstHit(section, p.open_point, p.direction);
    if (!hit) {
      r.invalid_reason = "finger " + std::to_string(i + 1) + " misses the boundary";
      return r;
    }
    FingerTouch t{p.open_point, p.direction, hit->point, hit->outward_normal, hit->s};
    r.terms.orth += std::pow(1.0 + p.direction.dot(hit->outward_normal), 2);
    sum_d += p.direction;
    torque += cross2(hit->point - c, p.direction) / rho;
    s_min = std::min(s_min, hit->s);
    s_max = std::max(s_max, hit->s);
    r.touches.push_back(t);
  }
  r.terms.force = sum_d.squaredNorm();
  r.terms.torque_signed = torque;
  r.terms.torque = torque * torque;
  r.terms.simultaneous = std::pow(s_max - s_min, 2) / (rho * rho);
  r.terms.f2d = w.orth * r.terms.orth + w.force * r.terms.force + w.torque * r.terms.torque +
                w.simultaneous * r.terms.simultaneous;
  r.valid = true;
  return r;
}

}  // namespace graspsim
