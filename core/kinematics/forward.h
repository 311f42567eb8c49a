// Forward kinematics: world pose of every frame from joint positions and floating poses.
#pragma once

#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim {

// Motion of a joint at position q, in the child frame: rotation about / translation along the axis.
Pose jointMotion(const Joint& joint, double q);

// Fills state.X_WF for every frame (frames are ordered parents first, so one pass suffices).
void forwardKinematics(const SceneModel& model, SimState& state);

// Pose of one frame in the world, walking up its parents (does not touch state.X_WF).
Pose framePose(const SceneModel& model, const SimState& state, int frame);

}  // namespace graspsim
