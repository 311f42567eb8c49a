// Geometric Jacobian of a point on a frame with respect to a device's independent joints.
#pragma once

#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim {

// J (6 x ndof of the device, columns in Device::dofs order): rows 0-2 the linear velocity of the
// point p_F (given in frame F) in the world, rows 3-5 the angular velocity of F in the world.
// Coupled joints contribute to the column of the joint they follow (times their gain).
// Requires state.X_WF to be current (forwardKinematics).
MatX frameJacobian(const SceneModel& model, const SimState& state, int device, int frame,
                   const Vec3& p_F = Vec3::Zero());

}  // namespace graspsim
