#include "bench/baselines/bullet/raw_bullet_world.h"

namespace graspsim::raw_bullet {

RawBulletWorld::RawBulletWorld(const btVector3& gravity, int iterations)
    : dispatcher_(&config_), world_(&dispatcher_, &broadphase_, &solver_, &config_) {
  // The same solve as graspsim's Bullet backend (core/physics/bullet/bullet_engine.cc,
  // BulletEngine::build). Stock Bullet would solve one friction row per point (an anisotropic,
  // cheaper problem) and correct penetration by split impulses; neither would compare like with like.
  config_.setConvexConvexMultipointIterations(3, 3);
  world_.setGravity(gravity);
  btContactSolverInfo& solver = world_.getSolverInfo();
  solver.m_numIterations = iterations;
  solver.m_splitImpulse = 0;
  solver.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_USE_2_FRICTION_DIRECTIONS;
  solver.m_leastSquaresResidualThreshold = 0;
}

RawBulletWorld::~RawBulletWorld() {
  for (auto it = constraints_.rbegin(); it != constraints_.rend(); ++it) world_.removeConstraint(it->get());
  for (auto it = bodies_.rbegin(); it != bodies_.rend(); ++it) world_.removeRigidBody(it->get());
}

btRigidBody* RawBulletWorld::addBody(btCollisionShape* shape, double mass, const btVector3& inertia,
                                     const btTransform& X_WC, bool kinematic) {
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
  info.m_startWorldTransform = X_WC;
  auto body = std::make_unique<btRigidBody>(info);
  if (kinematic) body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  if (mass > 0 || kinematic) body->setActivationState(DISABLE_DEACTIVATION);  // as graspsim: nothing sleeps
  world_.addRigidBody(body.get());
  bodies_.push_back(std::move(body));
  return bodies_.back().get();
}

void RawBulletWorld::addConstraint(std::unique_ptr<btTypedConstraint> c) {
  world_.addConstraint(c.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
  constraints_.push_back(std::move(c));
}

int RawBulletWorld::contacts(const btCollisionObject* a, const btCollisionObject* b) const {
  int n = 0;
  for (int m = 0; m < dispatcher_.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher_.getManifoldByIndexInternal(m);
    const btCollisionObject *o0 = manifold->getBody0(), *o1 = manifold->getBody1();
    const bool ab = (a == nullptr || o0 == a) && (b == nullptr || o1 == b);
    const bool ba = (a == nullptr || o1 == a) && (b == nullptr || o0 == b);
    if (ab || ba) n += manifold->getNumContacts();
  }
  return n;
}

}  // namespace graspsim::raw_bullet
