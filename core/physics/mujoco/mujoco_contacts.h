// Contacts of the last MuJoCo step as graspsim Contacts: bodies and geometries from the geoms'
// origins, MuJoCo's contact frame and mj_contactForce() for the forces.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "core/physics/contact.h"
#include "core/physics/mujoco/mujoco_engine.h"

namespace graspsim {

// Appends every contact of `d` that is a constraint or lies within the margin (MuJoCo's exclude
// 0 or 1). a = geom1's body, b = geom2's: MuJoCo's normal points from geom1 to geom2 and its
// contact force acts on geom2 along (normal, tangent1, tangent2).
void readMujocoContacts(const mjModel* m, const mjData* d, const std::vector<MjGeomOrigin>& origin, ContactList& out);

}  // namespace graspsim
