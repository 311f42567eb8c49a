#include "core/control/pd_controller.h"

#include <algorithm>

namespace graspsim {

PdController::PdController(const SceneModel& model, std::vector<int> joints, PdGains gains)
    : model_(model), joints_(std::move(joints)), gains_(model.joints.size(), gains),
      q_ref_(VecX::Zero(model.joints.size())), qd_ref_(VecX::Zero(model.joints.size())) {
  for (int j : joints_) GRASPSIM_CHECK(j >= 0 && j < static_cast<int>(model.joints.size()), "joint index");
}

double jointInertia(const SceneModel& model, int joint) {
  SimState s = makeInitialState(model);
  const Joint& j = model.joints[joint];
  const Pose& X_WJ = s.X_WF[j.frame];
  const Vec3 axis = X_WJ.linear() * j.axis;
  double inertia = 0;
  for (const Body& b : model.bodies) {
    if (!model.isAtOrBelow(b.frame, j.frame)) continue;  // not moved by this joint
    const Pose& X_WB = s.X_WF[b.frame];
    const Vec3 com = X_WB * b.mass.com;
    if (j.type == JointType::Prismatic) {
      inertia += b.mass.mass;
      continue;
    }
    const Mat3 I_W = X_WB.linear() * b.mass.inertia * X_WB.linear().transpose();
    const Vec3 r = com - X_WJ.translation();
    const Vec3 r_perp = r - r.dot(axis) * axis;
    inertia += axis.dot(I_W * axis) + b.mass.mass * r_perp.squaredNorm();
  }
  return inertia;
}

PdGains stableGains(const SceneModel& model, int joint, double control_period, PdGains desired) {
  const double I = jointInertia(model, joint);
  if (!(I > 0) || !(control_period > 0)) return desired;
  PdGains g;
  g.kd = std::min(desired.kd, 0.5 * I / control_period);
  g.kp = std::min(desired.kp, 0.1 * I / (control_period * control_period));
  return g;
}

PdController PdController::forDevice(const SceneModel& model, int device, PdGains desired, double control_period) {
  PdController pd(model, model.devices[device].joints, desired);
  for (int j : model.devices[device].joints) pd.setGains(j, stableGains(model, j, control_period, desired));
  return pd;
}

PdController PdController::forRigidDeviceJoints(const SceneModel& model) {
  std::vector<int> driven;
  for (const auto& d : model.devices)
    for (int j : d.joints)
      if (model.bodies[model.frames[model.joints[j].frame].body].kind == BodyKind::Rigid) driven.push_back(j);
  return PdController(model, driven);
}

void PdController::setGains(int joint, PdGains gains) { gains_[joint] = gains; }

void PdController::setReference(int joint, double q_ref, double qd_ref) {
  q_ref_[joint] = q_ref;
  qd_ref_[joint] = qd_ref;
  for (int j : joints_) {
    const Joint& c = model_.joints[j];
    if (c.mimic == joint) {
      q_ref_[j] = c.gain * q_ref + c.offset;
      qd_ref_[j] = c.gain * qd_ref;
    }
  }
}

void PdController::holdCurrent(const SimState& state) {
  for (int j : joints_) {
    q_ref_[j] = state.q[j];
    qd_ref_[j] = 0;
  }
}

void PdController::computeEfforts(const SimState& state, VecX& tau) const {
  for (int j : joints_) {
    const PdGains& g = gains_[j];
    const double effort = model_.joints[j].limits.effort;
    const double t = g.kp * (q_ref_[j] - state.q[j]) + g.kd * (qd_ref_[j] - state.qd[j]);
    tau[j] += std::clamp(t, -effort, effort);
  }
}

}  // namespace graspsim
