#include "grasp/control/closing_motion.h"

#include <algorithm>
#include <cmath>

namespace graspsim {

std::vector<double> balancedShares(const std::vector<Vec2>& directions) {
  const size_t n = directions.size();
  std::vector<double> lambda(n, 1.0);
  for (int it = 0; it < 200; ++it) {
    Vec2 sum = Vec2::Zero();
    for (size_t i = 0; i < n; ++i) sum += lambda[i] * directions[i];
    for (size_t i = 0; i < n; ++i) lambda[i] = std::clamp(lambda[i] - 0.2 * sum.dot(directions[i]), 0.05, 1.0);
    const double top = *std::max_element(lambda.begin(), lambda.end());
    for (double& l : lambda) l /= top;
  }
  return lambda;
}

ClosingMotion::ClosingMotion(const HandModel& hand, const TactileControlParams& params) : hand_(hand), p_(params) {
  for (int i = 0; i < hand.numFingers(); ++i) {
    proximal_.push_back(hand.proximalJoint(i));
    distal_.push_back(hand.distalJoint(i));
  }
}

void ClosingMotion::start(const HandInterface& io) {
  const SceneModel& m = hand_.model();
  const SimState& state = io.reading();
  const int n = hand_.numFingers();
  // The pads' outward normals from forward kinematics (the sensor frames), not from any reading.
  std::vector<Vec2> h(n, Vec2::Zero());
  for (int i = 0; i < n; ++i) {
    const std::vector<int> pads = hand_.fingerPads(i);
    if (pads.empty()) continue;
    const Sensor& pad = m.sensors[pads.back()];
    const Vec3 normal = (state.X_WF[pad.frame] * pad.X_FS).linear().col(2);
    h[i] = normal.head<2>();
    if (h[i].norm() > 1e-9) h[i].normalize();
  }
  share_ = balancedShares(h);
  auto lead = [&](int joint, double share) {
    const double kp = std::max(1e-9, io.positionGain(joint));
    return std::min(p_.squeeze_lead, share * p_.grip_effort * m.joints[joint].limits.effort / kp);
  };
  prox_lead_.resize(n);
  dist_lead_.resize(n);
  q_prox_ref_.resize(n);
  q_dist_ref_.resize(n);
  for (int i = 0; i < n; ++i) {
    prox_lead_[i] = lead(proximal_[i], share_[i]);
    dist_lead_[i] = lead(distal_[i], share_[i]);
    q_prox_ref_[i] = state.q[proximal_[i]];
    q_dist_ref_[i] = state.q[distal_[i]];
  }
}

void ClosingMotion::advance(const SimState& state, double dt, int i, bool distal) {
  q_prox_ref_[i] = std::min(q_prox_ref_[i] + p_.closing_speed * dt, state.q[proximal_[i]] + prox_lead_[i]);
  if (distal)
    q_dist_ref_[i] = std::min(q_dist_ref_[i] + p_.distal_ratio * p_.closing_speed * dt, state.q[distal_[i]] + dist_lead_[i]);
}

bool ClosingMotion::atLead(const SimState& state, int joint, double lead, double ref) {
  // The reference has reached its lead (within 1 %): the joint does not follow it.
  return ref - state.q[joint] >= 0.99 * lead;
}

bool ClosingMotion::allAtLead(const SimState& state) const {
  for (int i = 0; i < hand_.numFingers(); ++i)
    if (!atLead(state, proximal_[i], prox_lead_[i], q_prox_ref_[i]) || !atLead(state, distal_[i], dist_lead_[i], q_dist_ref_[i]))
      return false;
  return true;
}

std::vector<int> ClosingMotion::fingerJoints() const {
  std::vector<int> joints;
  for (size_t i = 0; i < proximal_.size(); ++i) {
    joints.push_back(proximal_[i]);
    joints.push_back(distal_[i]);
  }
  return joints;
}

void ClosingMotion::command(HandInterface& io) const {
  for (int i = 0; i < hand_.numFingers(); ++i) {
    io.commandJoint(proximal_[i], q_prox_ref_[i]);
    io.commandJoint(distal_[i], q_dist_ref_[i]);
  }
}

}  // namespace graspsim
