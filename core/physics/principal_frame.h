// The frame an engine simulates a rigid body in: ODE and Bullet put a body's origin at its centre
// of mass and take a diagonal inertia, while graspsim states are poses of the body frame. This file
// finds that principal frame and converts states between the two; it has no engine types, so every
// backend and benchmark baseline shares it and it can be tested exactly on its own.
#pragma once

#include "core/physics/physics_engine.h"

namespace graspsim {

struct PrincipalFrame {
  Pose X_BC = Pose::Identity();  // centre-of-mass frame C (principal axes, right-handed) in the body frame
  Vec3 moments = Vec3::Zero();   // principal moments of inertia about the COM, along C's axes [kg m^2]
};

// Principal axes of `mass` (COM and inertia in the body frame). An inertia that is already
// diagonal keeps the body axes, so simple bodies need no rotation at all.
PrincipalFrame principalFrame(const MassProperties& mass);

// Pose and velocity of C (velocity of the COM point) from those of the body frame B, and back.
// w is the angular velocity, in world axes, shared by both frames.
void comFromBody(const Pose& X_BC, const BodyState& body, Pose& X_WC, Vec3& v_WC);
BodyState bodyFromCom(const Pose& X_BC, const Pose& X_WC, const Vec3& v_WC, const Vec3& w_W);

}  // namespace graspsim
