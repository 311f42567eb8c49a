// Private to core/physics/bullet (and its tests): the Bullet engine with the backend's own options,
// which the registry (createPhysicsEngine) always leaves at their defaults. The options only switch
// between paths that must give the same results, so tests can show they do.
#pragma once

#include <memory>

#include "core/physics/physics_engine.h"

namespace graspsim::bullet_detail {

struct BulletEngineOptions {
  // Primitive-vs-triangle-mesh pairs leave out triangles out of contact reach before Bullet's
  // per-triangle GJK (mesh_pairs.h); false: Bullet's own convex-concave algorithm.
  bool skip_unreachable_triangles = true;
};

std::unique_ptr<PhysicsEngine> makeBulletEngine(SceneModelPtr model, const PhysicsConfig& config,
                                                const BulletEngineOptions& options);

}  // namespace graspsim::bullet_detail
