// What a grasp controller reads of the hand and commands to it. The simulator (SimHand,
// grasp/control/sim_robot.h), a recorded trial (ReplayHand, grasp/control/replay_source.h) and a
// real SDH driver (docs/hardware-interfaces.md) implement it; the controllers know nothing else
// of where their joints come from.
#pragma once

#include "core/scene/state.h"

namespace graspsim {

class HandInterface {
 public:
  virtual ~HandInterface() = default;
  // The latest joint reading as a model state: time [s], q [rad] and qd [rad/s] of every joint of
  // the model (arm and hand, model order), and X_WF, the world pose of every robot frame by forward
  // kinematics of those joints. Floating bodies (the object) are not part of the reading.
  virtual const SimState& reading() const = 0;
  // [N m/rad] the position gain of `joint`'s servo: the controller sizes its squeeze from it.
  virtual double positionGain(int joint) const = 0;
  // A joint target q [rad] with velocity feed-forward qd [rad/s] for an actuated joint (joints
  // coupled to it follow it, as on the SDH).
  virtual void commandJoint(int joint, double q_target, double qd_target = 0) = 0;
};

}  // namespace graspsim
