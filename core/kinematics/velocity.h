// Spatial velocities of every frame from joint velocities and floating twists.
#pragma once

#include <vector>

#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim {

// (nframe) velocity of each frame's origin and its angular velocity, world axes. Requires
// state.X_WF to be current.
std::vector<Twist> frameVelocities(const SceneModel& model, const SimState& state);

// The same for `frames` only (as forwardKinematics() restricted to them takes them), into V
// (nframe; the other entries are left as they are). Requires state.X_WF current for those frames.
void frameVelocities(const SceneModel& model, const SimState& state, const std::vector<int>& frames, std::vector<Twist>& V);

}  // namespace graspsim
