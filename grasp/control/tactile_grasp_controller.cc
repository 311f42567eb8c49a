#include "grasp/control/tactile_grasp_controller.h"

#include <algorithm>
#include <cmath>

namespace graspsim {

TactileGraspController::TactileGraspController(const HandModel& hand, const TactileInterface& tactile,
                                               TactileControlParams params)
    : hand_(hand), tactile_(tactile), p_(params), motion_(hand, params),
      rest_(motion_.fingerJoints(), params.stopped_speed, params.stopped_time) {
  p_.validate();
  for (int i = 0; i < hand.numFingers(); ++i) {
    distal_.push_back(hand.distalJoint(i));
    pads_.push_back(hand.fingerPads(i));
  }
}

void TactileGraspController::start(const HandInterface& hand) {
  motion_.start(hand);
  phase_ = GraspPhase::Closing;
  touched_.assign(hand_.numFingers(), false);
  rest_.reset();
  elapsed_ = 0;
  estimate_ = Estimate{};
}

void TactileGraspController::update(HandInterface& hand, double dt) {
  if (finished()) return;
  const SimState& state = hand.reading();
  elapsed_ += dt;
  readTactile(state);
  if (phase_ == GraspPhase::Controlling) updateControlling(state, dt);
  else updateClosing(state, dt);
  if (!finished() && elapsed_ > p_.timeout) phase_ = GraspPhase::TimedOut;
  motion_.command(hand);
}

void TactileGraspController::updateClosing(const SimState& state, double dt) {
  const int n = hand_.numFingers();
  int touching = 0;
  for (int i = 0; i < n; ++i) {
    if (estimate_.force[i] >= p_.touch_force) touched_[i] = true;
    motion_.advance(state, dt, i, true);
    touching += touched_[i];
  }
  const bool held = rest_.update(state, dt) && motion_.allAtLead(state);
  phase_ = touching == n ? GraspPhase::Controlling : touching > 0 ? GraspPhase::WaitingForOthers : GraspPhase::Closing;
  if (touching < n && held) phase_ = GraspPhase::Done;  // held without all pads touching
  if (phase_ == GraspPhase::Controlling) rest_.reset();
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
    const TactileFrame* last = nullptr;
    for (int s : pads_[i]) {
      const TactileFrame* fr = tactile_.frame(s);
      if (!fr) continue;
      f += fr->total_force;
      weighted += fr->total_force * fr->centroid_W;
      normal += fr->total_force * fr->normal_W;
      last = fr;
    }
    estimate_.force[i] = f;
    if (f > 0) {
      estimate_.centroid[i] = weighted / f;
      estimate_.normal[i] = normal.normalized();
    } else if (last) {
      estimate_.normal[i] = last->normal_W;
    }
    estimate_.alpha[i] = fingerTilt(state, i);
  }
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

void TactileGraspController::updateControlling(const SimState& state, double dt) {
  const Vec3 R = updateObjective();
  for (int i = 0; i < hand_.numFingers(); ++i) {
    motion_.advance(state, dt, i, false);  // the proximal joint squeezes as in case 1
    motion_.setDistalReference(i, tiltStep(state, i, R, dt));
  }
  // Done when every finger joint has come to rest.
  if (rest_.update(state, dt)) phase_ = GraspPhase::Done;
}

}  // namespace graspsim
