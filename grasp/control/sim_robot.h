// The simulator behind the robot interfaces: the hand is the Simulator's joint state driven by a
// PdController (joint targets become PD references), the arm its kinematic joints, the pads the
// TactileSystem's arrays. Trials (grasp/trial/trial_phases.h) and the controller tests talk to
// the robot only through these.
#pragma once

#include <vector>

#include "core/control/pd_controller.h"
#include "core/sensors/tactile_array.h"
#include "core/sim/simulator.h"
#include "grasp/control/arm_interface.h"
#include "grasp/control/hand_interface.h"
#include "grasp/control/tactile_interface.h"

namespace graspsim {

class SimHand : public HandInterface {
 public:
  SimHand(const Simulator& sim, PdController& pd) : sim_(sim), pd_(pd) {}
  const SimState& reading() const override { return sim_.state(); }
  double positionGain(int joint) const override { return pd_.gains(joint).kp; }
  void commandJoint(int joint, double q_target, double qd_target) override { pd_.setReference(joint, q_target, qd_target); }

 private:
  const Simulator& sim_;
  PdController& pd_;
};

// The arm of `device` as kinematic joints of the simulator, its flange the model's frame `flange`.
class SimArm : public ArmInterface {
 public:
  SimArm(Simulator& sim, int device, int flange);
  int numJoints() const override { return static_cast<int>(dofs_.size()); }
  const SimState& reading() const override { return sim_.state(); }
  VecX jointPositions() const override;
  Pose flangePose() const override { return sim_.state().X_WF[flange_]; }
  void moveJoints(const VecX& q, const VecX& qd) override;

 private:
  Simulator& sim_;
  int device_;
  std::vector<int> dofs_;
  int flange_;
};

// The frames of a TactileSystem's arrays, by the model's sensor index.
class SimTactile : public TactileInterface {
 public:
  SimTactile(const SceneModel& model, const TactileSystem& tactile);
  const TactileFrame* frame(int sensor) const override;

 private:
  const TactileSystem& tactile_;
  std::vector<const TactileArray*> by_sensor_;  // (nsensor) null for sensors that are no pad
};

}  // namespace graspsim
