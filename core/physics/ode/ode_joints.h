// Joint constraints of the ODE backend: hinges and sliders for the model's joints with rigid
// children, fixed joints for welds, all from describeArticulation() so every backend agrees.
#pragma once

#include <ode/ode.h>

#include <vector>

#include "core/physics/articulation.h"

namespace graspsim {

struct OdeJoint {
  dJointID id = nullptr;
  int parent_body = -1;  // model body indices; -1 the world
  int child_body = -1;
};

// Creates every joint and weld of `art`. `bodies` (nbody) are the ODE bodies (null for fixed
// bodies, which attach as the world) and must be posed at the model's zero configuration given
// by X_WB (nbody): ODE takes the relative pose at creation as angle / position 0, which is then
// exactly jointPositionFromPoses()'s zero. The child is ODE body 1, so ODE's hinge angle and
// slider position have our sign (positive: child turns right-handed about / moves along the axis).
std::vector<OdeJoint> createOdeJoints(dWorldID world, const SceneModel& model, const Articulation& art,
                                      const std::vector<dBodyID>& bodies, const std::vector<Pose>& X_WB);

}  // namespace graspsim
