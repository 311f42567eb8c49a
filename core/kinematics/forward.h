// Forward kinematics: world pose of every frame from joint positions and floating poses.
#pragma once

#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim {

// Motion of a joint at position q, in the child frame: rotation about / translation along the axis.
Pose jointMotion(const Joint& joint, double q);

// Fills state.X_WF for every frame (frames are ordered parents first, so one pass suffices).
void forwardKinematics(const SceneModel& model, SimState& state);

// Fills state.X_WF only for `frames` (ascending, each frame's parent in the list or the world, e.g.
// framesAbove()); the other entries are left as they are. X_WF must have one entry per frame.
void forwardKinematics(const SceneModel& model, SimState& state, const std::vector<int>& frames);

// The given frames and all their ancestors (the world excluded), ascending: what the restricted
// forwardKinematics() needs to place them.
std::vector<int> framesAbove(const SceneModel& model, const std::vector<int>& frames);

// Pose of one frame in the world, walking up its parents (does not touch state.X_WF).
Pose framePose(const SceneModel& model, const SimState& state, int frame);

}  // namespace graspsim
