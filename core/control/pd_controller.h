// PD joint position control with velocity feed-forward, effort-limited:
//   tau = kp (q_ref - q) + kd (qd_ref - qd), clamped to the joint's effort limit.
// Coupled (mimic) joints are driven too, towards gain * ref[master] + offset: ODE and Bullet do
// not gear them, and where MuJoCo does the drive agrees with its gear (core/physics/README.md).
#pragma once

#include <vector>

#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim {

struct PdGains {
  double kp = 20.0;  // [N m/rad] or [N/m]
  double kd = 0.15;  // [N m s/rad] or [N s/m]
};

// Gains that an explicit PD running every `control_period` can apply to `joint` without going
// unstable: kd <= 0.5 I / T and kp <= 0.1 I / T^2, with I the inertia of everything the joint moves
// about its axis (at the model's zero configuration). Light links (the SDH's distal phalanx,
// I ~ 1e-4 kg m^2) need far lower damping than the 0.15 that suits the proximal joint.
PdGains stableGains(const SceneModel& model, int joint, double control_period, PdGains desired = {});
// Inertia about the joint axis of all bodies moved by the joint [kg m^2] (or mass [kg], prismatic).
double jointInertia(const SceneModel& model, int joint);

class PdController {
 public:
  // Drives the given joints (e.g. a device's dofs and the joints coupled to them).
  PdController(const SceneModel& model, std::vector<int> joints, PdGains gains = {});
  // All joints of a device, including coupled ones.
  // With gains = stableGains(desired) per joint for the given control period.
  static PdController forDevice(const SceneModel& model, int device, PdGains desired = {}, double control_period = 0.001);
  // Every device joint that moves a rigid body, with the default gains (kinematic joints are
  // commanded directly, not through PD): what `graspsim sim` and the Python Simulator hold.
  static PdController forRigidDeviceJoints(const SceneModel& model);

  void setGains(int joint, PdGains gains);
  const PdGains& gains(int joint) const { return gains_[joint]; }
  // References for one driven joint; coupled joints follow their master's reference.
  void setReference(int joint, double q_ref, double qd_ref = 0);
  double reference(int joint) const { return q_ref_[joint]; }
  double velocityReference(int joint) const { return qd_ref_[joint]; }
  // Holds every driven joint where the state has it now.
  void holdCurrent(const SimState& state);
  // Adds this controller's efforts for its joints into tau (njoint).
  void computeEfforts(const SimState& state, VecX& tau) const;
  const std::vector<int>& joints() const { return joints_; }

 private:
  const SceneModel& model_;
  std::vector<int> joints_;
  std::vector<PdGains> gains_;  // (njoint)
  VecX q_ref_, qd_ref_;         // (njoint)
};

}  // namespace graspsim
