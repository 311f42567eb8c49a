// What the trial protocol reads of the arm and commands to it: joint and flange (Cartesian) pose,
// and a move command of joint targets with velocity feed-forward, streamed every control period.
// The simulator implements it (SimArm, grasp/control/sim_robot.h); a real LWA3 driver would too
// (docs/hardware-interfaces.md).
#pragma once

#include "core/common/math.h"
#include "core/scene/state.h"

namespace graspsim {

class ArmInterface {
 public:
  virtual ~ArmInterface() = default;
  virtual int numJoints() const = 0;
  // The latest reading of the robot as a model state (q, qd, X_WF by forward kinematics): the
  // context inverse kinematics starts from.
  virtual const SimState& reading() const = 0;
  // [rad] the arm's joint positions, in its device's dof order.
  virtual VecX jointPositions() const = 0;
  // The flange's pose in the world (forward kinematics of the reading).
  virtual Pose flangePose() const = 0;
  // Move command: joint targets q [rad] with velocities qd [rad/s], device dof order.
  virtual void moveJoints(const VecX& q, const VecX& qd) = 0;
};

}  // namespace graspsim
