#include "core/control/pd_controller.h"

#include <algorithm>

namespace graspsim {

PdController::PdController(const SceneModel& model, std::vector<int> joints, PdGains gains)
    : model_(model), joints_(std::move(joints)), gains_(model.joints.size(), gains),
      q_ref_(VecX::Zero(model.joints.size())), qd_ref_(VecX::Zero(model.joints.size())) {
  for (int j : joints_) GRASPSIM_CHECK(j >= 0 && j < static_cast<int>(model.joints.size()), "joint index");
}

PdController PdController::forDevice(const SceneModel& model, int device, PdGains gains) {
  return PdController(model, model.devices[device].joints, gains);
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
