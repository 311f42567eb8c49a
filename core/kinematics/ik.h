// Inverse kinematics for a device: put a frame of the device at a target pose in the world.
#pragma once

#include <cstdint>
#include <string>

#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim {

struct IkOptions {
  double position_tolerance = 1e-7;  // [m]
  double rotation_tolerance = 1e-7;  // [rad]
  int max_iterations = 200;          // per attempt
  int restarts = 20;                 // extra attempts from random joint positions within limits
  double damping = 1e-3;             // initial damping of the damped least squares step
  uint64_t seed = 1;                 // for the restarts; same seed, same answer
};

struct IkResult {
  bool success = false;
  VecX q;                   // device dofs (Device::dofs order), within limits; best found if !success
  double position_error = 0;  // [m] at q
  double rotation_error = 0;  // [rad] at q
  int iterations = 0;         // total over attempts
  std::string failure;      // why it failed, for the user
};

// Solves for the device dofs so that frame `frame` reaches X_W_target. Other joints and floating
// frames are taken from `state` (which is not modified). q_start: initial guess (size ndof) or empty
// for the state's current values. Never returns a pose outside joint limits; reports failure rather
// than a wrong answer.
IkResult solveIk(const SceneModel& model, const SimState& state, int device, int frame, const Pose& X_W_target,
                 const VecX& q_start = VecX(), const IkOptions& options = {});

// Writes device dofs into a state (and the coupled joints following them), then forward kinematics.
void setDeviceDofs(const SceneModel& model, SimState& state, int device, const VecX& q);
VecX deviceDofs(const SceneModel& model, const SimState& state, int device);

}  // namespace graspsim
