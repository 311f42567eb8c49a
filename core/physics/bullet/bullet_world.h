// Private to core/physics/bullet: the pieces of Bullet we extend, each without global state.
//
//  - taggingNearCallback: Bullet's default near callback, except that every new contact point is
//    tagged with the geometry indices of its two sides (found from the collision-object wrappers,
//    so it works through compounds, triangle meshes and GImpact alike), and that a body may
//    collide with fixed bodies through a different shape (shapeAgainst).
//  - ContactParameters: run on every manifold after collision detection and before the solver:
//    writes the material pair's friction and restitution and the contact's stiffness and damping
//    into each point, and trims manifolds to max_contacts_per_pair. This replaces Bullet's
//    per-object friction product and the global gContactAddedCallback.
//  - PairFilter: which body pairs may collide (broadphase filter, per world).
//  - ConeFrictionSolver: the sequential-impulse solver with each contact's two friction impulses
//    put back onto the circular Coulomb cone after every iteration, against the slip when the
//    contact slides (Bullet alone clamps each direction separately: a pyramid allowing sqrt(2) mu,
//    and sliding friction partly spent sideways); and with friction rows that see the step's
//    torque impulses (Bullet's leave them out, see convertContacts).
//  - DynamicsWorld: runs ContactParameters before the solver, and leaves kinematic bodies' velocities
//    to the caller (Bullet would derive them from the pose change, which we apply after the step).
#pragma once

#include <vector>

#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>

#include "core/physics/physics_config.h"
#include "core/scene/model.h"

namespace graspsim::bullet_detail {

// btManifoldPoint::m_partId0/1 value marking m_index0/1 as our geometry index.
constexpr int kGeometryTag = -1000;

void taggingNearCallback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher, const btDispatcherInfo& info);

// The shape `self` collides with against `other`: the collision object's user pointer (a
// btCollisionShape, see BodyShapes::against_fixed) when `other` is static, else its own shape.
const btCollisionShape* shapeAgainst(const btCollisionObject* self, const btCollisionObject* other);

// Geometry index of side 0 (the manifold's body 0) or 1 of a point; -1 if untagged.
int pointGeometry(const btManifoldPoint& point, int side);

class ContactParameters {
 public:
  // Collision objects carry their body index as user index.
  ContactParameters(const SceneModel& model, const ContactModelConfig& config, double dt);
  void apply(btCollisionDispatcher& dispatcher) const;
  const ContactProperties& pair(int body_a, int geom_a, int body_b, int geom_b) const;

 private:
  int material(int body, int geom) const;
  const SceneModel& model_;
  ContactModelConfig config_;
  double dt_;
  std::vector<double> mass_;                    // (nbody) [kg] rigid bodies, 0 otherwise
  std::vector<ContactProperties> pair_table_;   // (nmaterial x nmaterial)
};

class PairFilter : public btOverlapFilterCallback {
 public:
  explicit PairFilter(const SceneModel& model);
  bool needBroadphaseCollision(btBroadphaseProxy* proxy0, btBroadphaseProxy* proxy1) const override;
  bool collides(int body_a, int body_b) const { return allowed_[body_a * n_ + body_b] != 0; }

 private:
  int n_;
  std::vector<char> allowed_;  // (nbody x nbody)
};

class ConeFrictionSolver : public btSequentialImpulseConstraintSolver {
 public:
  // Tangential speed [m/s] above which a contact on its cone's edge counts as sliding.
  static constexpr double kSlipSpeed = 1e-3;

 protected:
  // Bullet's contact rows, then each new friction row's target corrected for the bodies' external
  // torque impulses (applied torques x dt, gyroscopic term), which Bullet's friction rows alone
  // leave out of the relative velocity they null (its normal and joint rows include them).
  void convertContacts(btPersistentManifold** manifoldPtr, int numManifolds, const btContactSolverInfo& infoGlobal) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                btPersistentManifold** manifoldPtr, int numManifolds, btTypedConstraint** constraints,
                                int numConstraints, const btContactSolverInfo& infoGlobal,
                                btIDebugDraw* debugDrawer) override;

 private:
  void projectFrictionOntoCones();
  btScalar rowVelocity(const btSolverConstraint& row);
  void applyRowImpulse(btSolverConstraint& row, btScalar delta);
};

class DynamicsWorld : public btDiscreteDynamicsWorld {
 public:
  DynamicsWorld(btCollisionDispatcher* dispatcher, btBroadphaseInterface* broadphase, btConstraintSolver* solver,
                btCollisionConfiguration* configuration, const ContactParameters* contact_parameters)
      : btDiscreteDynamicsWorld(dispatcher, broadphase, solver, configuration),
        dispatcher_(dispatcher),
        contact_parameters_(contact_parameters) {}

 protected:
  void saveKinematicState(btScalar) override {}
  void solveConstraints(btContactSolverInfo& solver_info) override;

 private:
  btCollisionDispatcher* dispatcher_;
  const ContactParameters* contact_parameters_;
};

}  // namespace graspsim::bullet_detail
