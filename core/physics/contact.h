// Engine-independent contacts: everything above the engine interface (sensors, controllers, grasp
// logic, quality) sees only these.
#pragma once

#include <vector>

#include "core/common/math.h"

namespace graspsim {

struct Contact {
  int body_a = -1, body_b = -1;  // body indices in the SceneModel (-1: none, e.g. extra geometry)
  int geom_a = -1, geom_b = -1;  // geometry index within each body
  Vec3 p_W = Vec3::Zero();       // contact point in the world [m] (midway between the surfaces)
  Vec3 n_W = Vec3::UnitZ();      // unit normal in the world, pointing from a towards b
  double depth = 0;              // penetration depth [m], >= 0 when touching
  double normal_force = 0;       // [N] >= 0, magnitude of the normal force on b (along +n_W)
  Vec3 friction_W = Vec3::Zero();  // [N] tangential force on b, orthogonal to n_W
  // Force on b from a: normal_force * n_W + friction_W; on a the opposite.
  Vec3 force_on_b() const { return normal_force * n_W + friction_W; }
};

using ContactList = std::vector<Contact>;

}  // namespace graspsim
