#include "grasp/control/tactile_grasp_controller.h"

#include <algorithm>
#include <cmath>

namespace graspsim {

const char* graspPhaseName(GraspPhase p) {
  switch (p) {
    case GraspPhase::Closing: return "closing";
    case GraspPhase::WaitingForOthers: return "waiting_for_others";
    case GraspPhase::Controlling: return "controlling";
    case GraspPhase::Done: return "done";
    case GraspPhase::TimedOut: return "timed_out";
  }
  return "?";
}

void TactileControlParams::validate() const {
  auto bad = [](const std::string& f, const std::string& what) {
    throw InputError(SourceLoc{"grasp control", 0}, "'" + f + "' " + what);
  };
  for (auto [v, f] : {std::pair{b1, "b1"}, {b2, "b2"}, {b3, "b3"}})
    if (!std::isfinite(v) || v < 0) bad(f, "must be a finite number >= 0");
  for (auto [v, f] : {std::pair{closing_speed, "closing_speed"}, {touch_force, "touch_force"}, {squeeze_lead, "squeeze_lead"},
                      {step_size, "step_size"}, {grip_effort, "grip_effort"}, {max_alpha_rate, "max_alpha_rate"}, {stopped_speed, "stopped_speed"},
                      {stopped_time, "stopped_time"}, {timeout, "timeout"}})
    if (!std::isfinite(v) || v <= 0) bad(f, "must be a finite number > 0");
  if (!std::isfinite(distal_ratio) || distal_ratio < 0 || distal_ratio > 2) bad("distal_ratio", "must be in [0, 2]");
}

TactileGraspController::TactileGraspController(const HandModel& hand, const TactileSystem& tactile,
                                               TactileControlParams params)
    : hand_(hand), tactile_(tactile), p_(params) {
  p_.validate();
  const SceneModel& m = hand.model();
  for (int i = 0; i < hand.numFingers(); ++i) {
    proximal_.push_back(hand.proximalJoint(i));
    distal_.push_back(hand.distalJoint(i));
    std::vector<const TactileArray*> pads;
    for (int s : hand.fingerPads(i)) pads.push_back(tactile.find(m.sensors[s].name));
    pads_.push_back(pads);
  }
}

void TactileGraspController::start(const SimState& state) {
  const int n = hand_.numFingers();
  phase_ = GraspPhase::Closing;
  touched_.assign(n, false);
  q_prox_ref_.resize(n);
  q_dist_ref_.resize(n);
  for (int i = 0; i < n; ++i) {
    q_prox_ref_[i] = state.q[proximal_[i]];
    q_dist_ref_[i] = state.q[distal_[i]];
  }
  elapsed_ = stopped_for_ = 0;
  estimate_ = Estimate{};
}

double TactileGraspController::fingerTilt(const SimState& state, int i) const {
  // Angle of the distal (grasping) link from the downward vertical, positive when its lower end
  // has moved inwards, in the finger's flexion plane.
  const Mat3 R = state.X_WF[hand_.distalFrame(i)].linear();
  const Vec3 along = R.col(2);                     // link axis, towards the tip
  const Vec3 axis = R * hand_.model().joints[distal_[i]].axis;  // flexion axis
  const Vec3 inward = axis.cross(Vec3::UnitZ()).normalized();   // closing moves the tip this way
  // Sign convention: positive flexion about `axis` swings the tip towards `inward` when vertical.
  const Vec3 tip_motion = axis.cross(-Vec3::UnitZ());
  const double sign = tip_motion.dot(inward) >= 0 ? 1.0 : -1.0;
  return std::atan2(sign * along.dot(inward), -along.z());
}

void TactileGraspController::readTactile(const SimState& state) {
  const int n = hand_.numFingers();
  estimate_.force.assign(n, 0.0);
  estimate_.centroid.assign(n, Vec3::Zero());
  estimate_.normal.assign(n, Vec3::UnitZ());
  estimate_.alpha.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    Vec3 weighted = Vec3::Zero(), normal = Vec3::Zero();
    double f = 0;
    for (const TactileArray* pad : pads_[i]) {
      if (!pad) continue;
      const TactileFrame& fr = pad->frame();
      f += fr.total_force;
      weighted += fr.total_force * fr.centroid_W;
      normal += fr.total_force * fr.normal_W;
    }
    estimate_.force[i] = f;
    if (f > 0) {
      estimate_.centroid[i] = weighted / f;
      estimate_.normal[i] = normal.normalized();
    } else if (!pads_[i].empty() && pads_[i].back()) {
      estimate_.normal[i] = pads_[i].back()->frame().normal_W;
    }
    estimate_.alpha[i] = fingerTilt(state, i);
  }
}

std::vector<double> TactileGraspController::balancedShares() const {
  const int n = hand_.numFingers();
  std::vector<Vec2> h(n);
  for (int i = 0; i < n; ++i) {
    const Vec3& nrm = estimate_.normal[i];
    h[i] = Vec2(nrm.x(), nrm.y());
    if (h[i].norm() > 1e-9) h[i].normalize();
  }
  // Projected gradient on |sum lambda_i h_i|^2 over the box [0, 1], then scaled so max = 1.
  std::vector<double> lambda(n, 1.0);
  for (int it = 0; it < 200; ++it) {
    Vec2 sum = Vec2::Zero();
    for (int i = 0; i < n; ++i) sum += lambda[i] * h[i];
    for (int i = 0; i < n; ++i) lambda[i] = std::clamp(lambda[i] - 0.2 * sum.dot(h[i]), 0.05, 1.0);
    const double top = *std::max_element(lambda.begin(), lambda.end());
    for (double& l : lambda) l /= top;
  }
  return lambda;
}

void TactileGraspController::update(const SimState& state, double dt, PdController& pd) {
  if (finished()) return;
  elapsed_ += dt;
  readTactile(state);
  if (phase_ == GraspPhase::Closing || phase_ == GraspPhase::WaitingForOthers) updateClosing(state, dt);
  else if (phase_ == GraspPhase::Controlling) updateControlling(state, dt, pd);
  if (!finished() && elapsed_ > p_.timeout) phase_ = GraspPhase::TimedOut;
  for (int i = 0; i < hand_.numFingers(); ++i) {
    pd.setReference(proximal_[i], q_prox_ref_[i]);
    pd.setReference(distal_[i], q_dist_ref_[i]);
  }
}

void TactileGraspController::updateClosing(const SimState& state, double dt) {
  const int n = hand_.numFingers();
  auto lead = [&](double ref, int joint, double max_lead) {
    return std::min(ref, state.q[joint] + max_lead);  // anti-windup: never far ahead of a blocked joint
  };
  int touching = 0;
  for (int i = 0; i < n; ++i) {
    if (!touched_[i] && estimate_.force[i] >= p_.touch_force) {
      touched_[i] = true;  // stop this finger where it is until the others touch
      q_prox_ref_[i] = state.q[proximal_[i]];
      q_dist_ref_[i] = state.q[distal_[i]];
    }
    if (!touched_[i]) {
      q_prox_ref_[i] = lead(q_prox_ref_[i] + p_.closing_speed * dt, proximal_[i], p_.squeeze_lead);
      q_dist_ref_[i] = lead(q_dist_ref_[i] + p_.distal_ratio * p_.closing_speed * dt, distal_[i], p_.squeeze_lead);
    }
    touching += touched_[i];
  }
  phase_ = touching == n ? GraspPhase::Controlling : touching > 0 ? GraspPhase::WaitingForOthers : GraspPhase::Closing;
}

Vec3 TactileGraspController::updateObjective() {
  // J = b1 F^2 + b2 T^2 - b3 sum z_i alpha_i, about the force-weighted contact centre R.
  const int n = hand_.numFingers();
  double F = 0, fsum = 0;
  Vec3 R = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    F += estimate_.force[i] * estimate_.normal[i].z();
    R += estimate_.force[i] * estimate_.centroid[i];
    fsum += estimate_.force[i];
  }
  if (fsum > 0) R /= fsum;
  Vec3 T = Vec3::Zero();
  for (int i = 0; i < n; ++i) T += (estimate_.centroid[i] - R).cross(estimate_.force[i] * estimate_.normal[i]);
  double J = p_.b1 * F * F + p_.b2 * T.squaredNorm();
  for (int i = 0; i < n; ++i) J -= p_.b3 * estimate_.centroid[i].z() * estimate_.alpha[i];
  estimate_.F = F;
  estimate_.T = T.norm();
  estimate_.J = J;
  estimate_torque_ = T;
  return R;
}

double TactileGraspController::tiltStep(const SimState& state, int i, const Vec3& R, double dt) const {
  // d n_i / d alpha_i = a_i x n_i (rotation about the distal flexion axis); a projected gradient
  // step on alpha_i, rate-limited, alpha_i >= 0. Returns the distal joint's new reference.
  const SceneModel& m = hand_.model();
  const double F = estimate_.F;
  const Vec3& T = estimate_torque_;
  const Vec3 axis = state.X_WF[hand_.distalFrame(i)].linear() * m.joints[distal_[i]].axis;
  const Vec3 dn = axis.cross(estimate_.normal[i]);
  const double dF = estimate_.force[i] * dn.z();
  const Vec3 dT = (estimate_.centroid[i] - R).cross(estimate_.force[i] * dn);
  const double grad = 2 * p_.b1 * F * dF + 2 * p_.b2 * T.dot(dT) - p_.b3 * estimate_.centroid[i].z();
  double alpha_target = std::max(0.0, estimate_.alpha[i] - p_.step_size * grad);
  const double max_change = p_.max_alpha_rate * dt;
  alpha_target = std::clamp(alpha_target, estimate_.alpha[i] - max_change, estimate_.alpha[i] + max_change);
  alpha_target = std::max(0.0, alpha_target);
  return state.q[distal_[i]] + (alpha_target - estimate_.alpha[i]);
}

void TactileGraspController::updateControlling(const SimState& state, double dt, const PdController& pd) {
  // Squeeze on: the proximal references lead the joints (the PD saturates at the effort limit).
  const int n = hand_.numFingers();
  const SceneModel& m = hand_.model();
  const bool use_tactile = p_.b1 > 0 || p_.b2 > 0 || p_.b3 > 0;
  const Vec3 R = updateObjective();
  const std::vector<double> share = balancedShares();
  for (int i = 0; i < n; ++i) {
    // Squeeze with the balanced share of the effort: the reference leads the joint by exactly
    // the angle at which the PD gives that torque when the object blocks the finger.
    const double kp = std::max(1e-9, pd.gains(proximal_[i]).kp);
    q_prox_ref_[i] = state.q[proximal_[i]] + share[i] * p_.grip_effort * m.joints[proximal_[i]].limits.effort / kp;
    if (use_tactile) {
      q_dist_ref_[i] = tiltStep(state, i, R, dt);
    } else {
      // Case 1: keep the approach motion going: the distal joint squeezes too, with the same
      // balanced share of its effort.
      const double kd = std::max(1e-9, pd.gains(distal_[i]).kp);
      q_dist_ref_[i] = state.q[distal_[i]] + share[i] * p_.grip_effort * m.joints[distal_[i]].limits.effort / kd;
    }
  }
  // Done when every finger joint has stopped for a while.
  double fastest = 0;
  for (int i = 0; i < n; ++i)
    fastest = std::max({fastest, std::abs(state.qd[proximal_[i]]), std::abs(state.qd[distal_[i]])});
  stopped_for_ = fastest < p_.stopped_speed ? stopped_for_ + dt : 0.0;
  if (stopped_for_ >= p_.stopped_time) phase_ = GraspPhase::Done;
}

}  // namespace graspsim
