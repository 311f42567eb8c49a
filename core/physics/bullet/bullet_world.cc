#include "core/physics/bullet/bullet_world.h"

#include <cmath>

#include <BulletCollision/BroadphaseCollision/btCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "core/physics/contact_spring.h"

namespace graspsim::bullet_detail {

// [SECTION] geometry tags ----------------------------------------------------------------------

namespace {

// The geometry a (possibly nested) wrapper belongs to: the nearest shape up the wrapper chain
// that carries a geometry index (compound children do; triangles and the compound do not).
int geometryOf(const btCollisionObjectWrapper* wrapper) {
  for (; wrapper != nullptr; wrapper = wrapper->m_parent)
    if (wrapper->m_shape != nullptr && wrapper->m_shape->getUserIndex() >= 0) return wrapper->m_shape->getUserIndex();
  return -1;
}

// Bullet's manifold result, but each point it adds carries our geometry indices in its
// m_index0/1 (m_partId0/1 = kGeometryTag). Bullet swaps them with the bodies when the manifold's
// order differs from the wrappers', so they always match the manifold's body 0 and 1.
class TaggingResult : public btManifoldResult {
 public:
  TaggingResult(const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b) : btManifoldResult(a, b) {
    m_partId0 = m_partId1 = m_index0 = m_index1 = -1;
  }
  void addContactPoint(const btVector3& normal_on_b, const btVector3& point_on_b, btScalar depth) override {
    const int part0 = m_partId0, part1 = m_partId1, index0 = m_index0, index1 = m_index1;
    m_partId0 = m_partId1 = kGeometryTag;
    m_index0 = geometryOf(m_body0Wrap);
    m_index1 = geometryOf(m_body1Wrap);
    btManifoldResult::addContactPoint(normal_on_b, point_on_b, depth);
    m_partId0 = part0;
    m_partId1 = part1;
    m_index0 = index0;
    m_index1 = index1;
  }
};

}  // namespace

const btCollisionShape* shapeAgainst(const btCollisionObject* self, const btCollisionObject* other) {
  if (other->isStaticObject() && self->getUserPointer() != nullptr)
    return static_cast<const btCollisionShape*>(self->getUserPointer());
  return self->getCollisionShape();
}

void taggingNearCallback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher, const btDispatcherInfo& info) {
  auto* object0 = static_cast<btCollisionObject*>(pair.m_pProxy0->m_clientObject);
  auto* object1 = static_cast<btCollisionObject*>(pair.m_pProxy1->m_clientObject);
  if (!dispatcher.needsCollision(object0, object1)) return;
  // Always the same shapes for a pair, so the pair's cached algorithm stays valid.
  btCollisionObjectWrapper wrap0(nullptr, shapeAgainst(object0, object1), object0, object0->getWorldTransform(), -1, -1);
  btCollisionObjectWrapper wrap1(nullptr, shapeAgainst(object1, object0), object1, object1->getWorldTransform(), -1, -1);
  if (pair.m_algorithm == nullptr)
    pair.m_algorithm = dispatcher.findAlgorithm(&wrap0, &wrap1, nullptr, BT_CONTACT_POINT_ALGORITHMS);
  if (pair.m_algorithm == nullptr) return;
  TaggingResult result(&wrap0, &wrap1);
  // Only discrete collision detection: continuous (time of impact) queries are never enabled.
  if (info.m_dispatchFunc == btDispatcherInfo::DISPATCH_DISCRETE)
    pair.m_algorithm->processCollision(&wrap0, &wrap1, info, &result);
}

int pointGeometry(const btManifoldPoint& point, int side) {
  if (side == 0) return point.m_partId0 == kGeometryTag ? point.m_index0 : -1;
  return point.m_partId1 == kGeometryTag ? point.m_index1 : -1;
}

// [SECTION] contact parameters -----------------------------------------------------------------

ContactParameters::ContactParameters(const SceneModel& model, const ContactModelConfig& config, double dt)
    : model_(model), config_(config), dt_(dt) {
  mass_.assign(model.bodies.size(), 0.0);
  for (size_t b = 0; b < model.bodies.size(); ++b)
    if (model.bodies[b].kind == BodyKind::Rigid) mass_[b] = model.bodies[b].mass.mass;
  const size_t n = model.materials.size();
  pair_table_.resize(n * n);
  for (size_t a = 0; a < n; ++a)
    for (size_t b = 0; b < n; ++b) pair_table_[a * n + b] = model.contact(static_cast<int>(a), static_cast<int>(b));
}

int ContactParameters::material(int body, int geom) const {
  const Body& b = model_.bodies[body];
  return geom >= 0 && geom < static_cast<int>(b.geometries.size()) ? b.geometries[geom].material : b.material;
}

const ContactProperties& ContactParameters::pair(int body_a, int geom_a, int body_b, int geom_b) const {
  const size_t n = model_.materials.size();
  return pair_table_[material(body_a, geom_a) * n + material(body_b, geom_b)];
}

namespace {
// Speed [m/s] at which the two sides of a contact approach each other (> 0: closing).
double approachSpeed(const btPersistentManifold& manifold, const btManifoldPoint& cp) {
  auto velocity = [](const btCollisionObject* object, const btVector3& p) {
    const btRigidBody* rb = btRigidBody::upcast(object);
    return rb ? rb->getVelocityInLocalPoint(p - rb->getCenterOfMassPosition()) : btVector3(0, 0, 0);
  };
  const btVector3 v = velocity(manifold.getBody0(), cp.getPositionWorldOnA()) - velocity(manifold.getBody1(), cp.getPositionWorldOnB());
  return -v.dot(cp.m_normalWorldOnB);  // the normal points from body 1 to body 0
}
}  // namespace

void ContactParameters::apply(btCollisionDispatcher& dispatcher) const {
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    // Keep the deepest points when a pair has more than allowed (Bullet keeps at most 4).
    while (manifold->getNumContacts() > config_.max_contacts_per_pair) {
      int shallowest = 0;
      for (int i = 1; i < manifold->getNumContacts(); ++i)
        if (manifold->getContactPoint(i).getDistance() > manifold->getContactPoint(shallowest).getDistance()) shallowest = i;
      manifold->removeContactPoint(shallowest);
    }
    const int body0 = manifold->getBody0()->getUserIndex(), body1 = manifold->getBody1()->getUserIndex();
    // k and c of core/physics/contact_spring.h; Bullet turns them into the row's ERP/CFM itself.
    const ContactSpring spring = contactSpring(config_, mass_[body0], mass_[body1]);
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      btManifoldPoint& cp = manifold->getContactPoint(i);
      const ContactProperties& props = pair(body0, pointGeometry(cp, 0), body1, pointGeometry(cp, 1));
      cp.m_combinedFriction = props.friction;
      cp.m_combinedRestitution = props.restitution;
      cp.m_combinedRollingFriction = 0;
      cp.m_combinedSpinningFriction = 0;
      // m_combinedContactStiffness1/Damping1 share storage with m_contactCFM/ERP (flags select).
      cp.m_contactPointFlags &= ~(BT_CONTACT_FLAG_HAS_CONTACT_CFM | BT_CONTACT_FLAG_HAS_CONTACT_ERP |
                                  BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING);
      if (props.restitution > 0 && approachSpeed(*manifold, cp) > config_.restitution_threshold) {
        // An impact that bounces: rigid for this step (cfm 0), or the spring's softness would
        // swallow most of the rebound the restitution asks for; and no position correction
        // (erp 0), which would add to it. The spring takes over once the bodies separate.
        cp.m_contactPointFlags |= BT_CONTACT_FLAG_HAS_CONTACT_CFM | BT_CONTACT_FLAG_HAS_CONTACT_ERP;
        cp.m_contactCFM = 0;
        cp.m_contactERP = 0;
      } else {
        cp.m_contactPointFlags |= BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
        cp.m_combinedContactStiffness1 = spring.stiffness;
        cp.m_combinedContactDamping1 = spring.damping;
      }
    }
  }
}

// [SECTION] pair filter ------------------------------------------------------------------------

PairFilter::PairFilter(const SceneModel& model) : n_(static_cast<int>(model.bodies.size())) {
  allowed_.assign(static_cast<size_t>(n_) * n_, 0);
  for (int a = 0; a < n_; ++a)
    for (int b = 0; b < n_; ++b) {
      const Body &ba = model.bodies[a], &bb = model.bodies[b];
      const bool dynamic = ba.kind == BodyKind::Rigid || bb.kind == BodyKind::Rigid;  // others exchange no force
      const bool adjacent = model.parentBody(a) == b || model.parentBody(b) == a;     // as CollisionWorld filters
      allowed_[a * n_ + b] = a != b && dynamic && !adjacent && !ba.geometries.empty() && !bb.geometries.empty();
    }
}

bool PairFilter::needBroadphaseCollision(btBroadphaseProxy* proxy0, btBroadphaseProxy* proxy1) const {
  const int a = static_cast<const btCollisionObject*>(proxy0->m_clientObject)->getUserIndex();
  const int b = static_cast<const btCollisionObject*>(proxy1->m_clientObject)->getUserIndex();
  return a >= 0 && b >= 0 && collides(a, b);
}

// [SECTION] solver -----------------------------------------------------------------------------

// Bullet (setupFrictionConstraintInternal) measures a friction row's relative velocity from each
// body's velocity plus its external force impulse, but without its external torque impulse
// (m_externalTorqueImpulse: the applied torque's I^-1 tau dt and the implicit gyroscopic
// correction), which the normal rows and the joint rows include and which the body gets at the end
// of the solve all the same. For a link driven by a joint torque (all our joint efforts are body
// torques) the joint rows turn that impulse into a rotation about the joint axis, part of it
// through the link's linear velocity; the friction rows see only that part, i.e. the link
// rotating the other way about its centre of mass (about the axis by tau dt (1/I_joint - 1/I_com)
// instead of tau dt / I_joint: the opposite sign, and for a finger link larger). They null, and
// past mu N oppose, a slip that is not there: a squeezing finger drags the object along its fake
// slip (a closing hand pushed the block into the table) and a lifting one lets it go. Adding the
// missing term to each row's target (rhs = -J v / (J M^-1 J^T)) makes the friction rows see the
// velocity the others see; the cone projection's slip (rowVelocity) reads the same target.
void ConeFrictionSolver::convertContacts(btPersistentManifold** manifoldPtr, int numManifolds,
                                         const btContactSolverInfo& infoGlobal) {
  const int first = m_tmpSolverContactFrictionConstraintPool.size();
  btSequentialImpulseConstraintSolver::convertContacts(manifoldPtr, numManifolds, infoGlobal);
  for (int i = first; i < m_tmpSolverContactFrictionConstraintPool.size(); ++i) {
    btSolverConstraint& row = m_tmpSolverContactFrictionConstraintPool[i];
    const btSolverBody& a = m_tmpSolverBodyPool[row.m_solverBodyIdA];
    const btSolverBody& b = m_tmpSolverBodyPool[row.m_solverBodyIdB];
    btScalar missing = 0;  // the row's velocity from the torque impulses
    if (a.m_originalBody != nullptr) missing += row.m_relpos1CrossNormal.dot(a.m_externalTorqueImpulse);
    if (b.m_originalBody != nullptr) missing += row.m_relpos2CrossNormal.dot(b.m_externalTorqueImpulse);
    row.m_rhs -= missing * row.m_jacDiagABInv;
  }
}

btScalar ConeFrictionSolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                                  btPersistentManifold** manifoldPtr, int numManifolds,
                                                  btTypedConstraint** constraints, int numConstraints,
                                                  const btContactSolverInfo& infoGlobal, btIDebugDraw* debugDrawer) {
  const btScalar residual = btSequentialImpulseConstraintSolver::solveSingleIteration(
      iteration, bodies, numBodies, manifoldPtr, numManifolds, constraints, numConstraints, infoGlobal, debugDrawer);
  if (infoGlobal.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) projectFrictionOntoCones();
  return residual;
}

void ConeFrictionSolver::applyRowImpulse(btSolverConstraint& row, btScalar delta) {
  btSolverBody& a = m_tmpSolverBodyPool[row.m_solverBodyIdA];
  btSolverBody& b = m_tmpSolverBodyPool[row.m_solverBodyIdB];
  a.internalApplyImpulse(row.m_contactNormal1 * a.internalGetInvMass(), row.m_angularComponentA, delta);
  b.internalApplyImpulse(row.m_contactNormal2 * b.internalGetInvMass(), row.m_angularComponentB, delta);
  row.m_appliedImpulse = row.m_appliedImpulse + delta;
}

// Relative velocity along a row now: the velocity the row saw at setup (its rhs, for rows without
// cfm or bias, is -v * jacDiagABInv) plus what the impulses applied since have changed.
btScalar ConeFrictionSolver::rowVelocity(const btSolverConstraint& row) {
  btSolverBody& a = m_tmpSolverBodyPool[row.m_solverBodyIdA];  // Bullet's accessors are non-const
  btSolverBody& b = m_tmpSolverBodyPool[row.m_solverBodyIdB];
  const btScalar initial = -row.m_rhs / row.m_jacDiagABInv;
  return initial + row.m_contactNormal1.dot(a.internalGetDeltaLinearVelocity()) +
         row.m_relpos1CrossNormal.dot(a.internalGetDeltaAngularVelocity()) +
         row.m_contactNormal2.dot(b.internalGetDeltaLinearVelocity()) +
         row.m_relpos2CrossNormal.dot(b.internalGetDeltaAngularVelocity());
}

// Each contact's friction rows are its m_frictionIndex and the next one (SOLVER_USE_2_FRICTION_DIRECTIONS,
// as solveGroupCacheFriendlyFinish reads them back). Where the pair leaves the cone |f| <= mu * normal,
// it is put back on the cone's edge: against the remaining slip if the contact still slips (Coulomb's
// maximal dissipation: a sliding box feels mu N against its motion, not part of it spent on
// internal forces the per-axis rows make up), else radially.
void ConeFrictionSolver::projectFrictionOntoCones() {
  const int num_friction = m_tmpSolverContactFrictionConstraintPool.size();
  for (int c = 0; c < m_tmpSolverContactConstraintPool.size(); ++c) {
    const btSolverConstraint& contact = m_tmpSolverContactConstraintPool[c];
    const int first = contact.m_frictionIndex;
    if (first < 0 || first + 1 >= num_friction) continue;
    btSolverConstraint& f1 = m_tmpSolverContactFrictionConstraintPool[first];
    btSolverConstraint& f2 = m_tmpSolverContactFrictionConstraintPool[first + 1];
    if (f1.m_frictionIndex != c || f2.m_frictionIndex != c) continue;
    const btScalar limit = f1.m_friction * btMax(btScalar(contact.m_appliedImpulse), btScalar(0));
    const btScalar t1 = f1.m_appliedImpulse, t2 = f2.m_appliedImpulse;
    const btScalar norm2 = t1 * t1 + t2 * t2;
    if (norm2 <= limit * limit) continue;
    const btScalar norm = std::sqrt(norm2);
    btScalar n1 = t1 / norm, n2 = t2 / norm;
    const btScalar v1 = rowVelocity(f1), v2 = rowVelocity(f2);
    const btScalar slip = std::sqrt(v1 * v1 + v2 * v2);
    if (slip > kSlipSpeed) {
      n1 = -v1 / slip;
      n2 = -v2 / slip;
    }
    applyRowImpulse(f1, limit * n1 - t1);
    applyRowImpulse(f2, limit * n2 - t2);
  }
}

// [SECTION] world ------------------------------------------------------------------------------

void DynamicsWorld::solveConstraints(btContactSolverInfo& solver_info) {
  if (contact_parameters_ != nullptr) contact_parameters_->apply(*dispatcher_);
  btDiscreteDynamicsWorld::solveConstraints(solver_info);
}

}  // namespace graspsim::bullet_detail
