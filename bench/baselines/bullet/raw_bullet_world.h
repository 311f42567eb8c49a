// The plain Bullet world the raw benchmark baselines (raw_boxes_bullet.cc, raw_hand_bullet.cc)
// share: stock Bullet classes only, with the solver settings graspsim's backend uses
// (core/physics/bullet/bullet_engine.cc), so a raw/ours ratio compares the same
// solve: 2 friction rows per contact point, warm starting, no split impulse, every iteration
// run, 3 perturbation iterations for extra convex contact points.
#pragma once

#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>

namespace graspsim::raw_bullet {

class RawBulletWorld {
 public:
  RawBulletWorld(const btVector3& gravity, int iterations);
  ~RawBulletWorld();
  RawBulletWorld(const RawBulletWorld&) = delete;
  RawBulletWorld& operator=(const RawBulletWorld&) = delete;

  // A body with the given shape (not owned), mass (0: static, or kinematic if `kinematic`),
  // principal inertia and pose of its centre of mass frame. The world owns it.
  btRigidBody* addBody(btCollisionShape* shape, double mass, const btVector3& inertia, const btTransform& X_WC,
                       bool kinematic = false);
  // A constraint (the world owns it); collisions between its two bodies are disabled.
  void addConstraint(std::unique_ptr<btTypedConstraint> c);
  void step(double dt) { world_.stepSimulation(dt, 0, dt); }  // exactly one internal step
  // Contact points of the last step between a and b (null: any object).
  int contacts(const btCollisionObject* a = nullptr, const btCollisionObject* b = nullptr) const;
  btDiscreteDynamicsWorld& world() { return world_; }

 private:
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints_;
};

}  // namespace graspsim::raw_bullet
