// SimState: everything about a scene that changes while it is simulated. A state is only
// meaningful with the SceneModel it was made for; free functions take (const model, state).
#pragma once

#include <vector>

#include "core/common/math.h"
#include "core/scene/model.h"

namespace graspsim {

// Spatial velocity of a floating frame, in the world frame, of the frame origin.
struct Twist {
  Vec3 linear = Vec3::Zero();   // [m/s]
  Vec3 angular = Vec3::Zero();  // [rad/s]
};

struct SimState {
  double time = 0;  // [s]
  VecX q;           // (njoint) joint positions [rad | m]; coupled joints hold their derived value
  VecX qd;          // (njoint) joint velocities [rad/s | m/s]
  VecX tau;         // (njoint) applied joint efforts [N m | N]
  std::vector<Pose> X_W_floating;  // (nfloating) pose of each floating frame in the world
  std::vector<Twist> V_W_floating;  // (nfloating) velocity of each floating frame

  // Filled by forwardKinematics(): pose of every frame in the world, (nframe).
  std::vector<Pose> X_WF;
};

// A state at rest: joints at 0 clamped into their limits (coupled joints derived), floating frames at
// their declared poses, world poses computed.
SimState makeInitialState(const SceneModel& model);

// Recompute coupled joint positions and velocities from the joints they follow.
void applyCouplings(const SceneModel& model, SimState& state);

// Set a floating frame's pose (e.g. to place an object); by frame or body name.
void setFloatingPose(const SceneModel& model, SimState& state, int frame, const Pose& X_WF);

}  // namespace graspsim
