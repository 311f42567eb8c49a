// The Bullet backend: btDiscreteDynamicsWorld with maximal coordinates. Every scene body is a
// btRigidBody (static for fixed bodies, CF_KINEMATIC_OBJECT for kinematic ones, dynamic for rigid
// ones); joints with rigid children are btHingeConstraint / btSliderConstraint, welds
// btFixedConstraint. How the contact model maps onto Bullet: README.md next to this file.
//
// [SECTION] body frames   [SECTION] world building   [SECTION] the engine   [SECTION] factory
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/Gimpact/btGImpactCollisionAlgorithm.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletDynamics/ConstraintSolver/btFixedConstraint.h>
#include <BulletDynamics/ConstraintSolver/btHingeConstraint.h>
#include <BulletDynamics/ConstraintSolver/btSliderConstraint.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "core/physics/articulation.h"
#include "core/physics/bullet/bullet_convert.h"
#include "core/physics/bullet/bullet_engine.h"
#include "core/physics/bullet/bullet_shapes.h"
#include "core/physics/bullet/bullet_world.h"
#include "core/physics/bullet/mesh_pairs.h"
#include "core/physics/engine_registry.h"
#include "core/physics/principal_frame.h"

namespace graspsim {

namespace {

using namespace bullet_detail;

// [SECTION] body frames ------------------------------------------------------------------------

// Bullet simulates a rigid body in its principal centre-of-mass frame C; fixed and kinematic
// bodies are simulated in their own frame (C = B).
struct BodyFrame {
  Pose X_BC = Pose::Identity();
  Pose X_CB = Pose::Identity();
  Vec3 principal_inertia = Vec3::Zero();  // [kg m^2] about C's axes
};

BodyFrame bodyFrame(const Body& body) {
  BodyFrame f;
  if (body.kind != BodyKind::Rigid) return f;
  const PrincipalFrame pf = principalFrame(body.mass);
  f.X_BC = pf.X_BC;
  f.X_CB = f.X_BC.inverse();
  f.principal_inertia = pf.moments.cwiseMax(0.0);
  return f;
}

// A rotation whose given column (0: x, 2: z) is the unit axis; the other two complete it.
Mat3 frameWithAxis(const Vec3& axis, int column) {
  const Vec3 e = axis.normalized();
  const Vec3 u = e.unitOrthogonal();
  Mat3 R;
  if (column == 2) R << u, e.cross(u), e;
  else R << e, u, e.cross(u);
  return R;
}

// What Bullet cannot simulate is bad input, named, rather than a crash deep inside Bullet.
void checkRepresentable(const SceneModel& model) {
  auto bad = [&](const Body& body, const std::string& what) {
    throw InputError(body.loc, "body '" + body.name + "': " + what + " (the Bullet engine cannot simulate it)");
  };
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  for (const Body& body : model.bodies) {
    if (body.kind == BodyKind::Rigid) {
      if (!positive(body.mass.mass)) bad(body, "a rigid body needs a finite mass > 0");
      if (!body.mass.inertia.allFinite() || !body.mass.com.allFinite()) bad(body, "non-finite inertia or centre of mass");
      if (bodyFrame(body).principal_inertia.minCoeff() <= 0) bad(body, "its inertia is not positive definite");
    }
    for (const Geometry& g : body.geometries) {
      const auto geometry = [&](const std::string& what) { bad(body, "geometry '" + g.name + "': " + what); };
      if (!g.X_BG.matrix().allFinite()) geometry("non-finite pose");
      if (const auto* box = std::get_if<BoxShape>(&g.shape); box && !(box->size.allFinite() && box->size.minCoeff() > 0))
        geometry("box sizes must be finite and > 0");
      if (const auto* sphere = std::get_if<SphereShape>(&g.shape); sphere && !positive(sphere->radius))
        geometry("sphere radius must be > 0");
      if (const auto* cyl = std::get_if<CylinderShape>(&g.shape); cyl && !(positive(cyl->radius) && positive(cyl->length)))
        geometry("cylinder radius and length must be > 0");
      if (const auto* cap = std::get_if<CapsuleShape>(&g.shape); cap && !(positive(cap->radius) && std::isfinite(cap->length) && cap->length >= 0))
        geometry("capsule radius must be > 0 and length >= 0");
      if (const auto* mesh = std::get_if<MeshShape>(&g.shape); mesh && (!mesh->mesh || !findMeshDefect(*mesh->mesh).empty()))
        geometry("unusable mesh" + (mesh->mesh ? ": " + findMeshDefect(*mesh->mesh) : std::string()));
    }
  }
}

// [SECTION] world building ---------------------------------------------------------------------

// Everything Bullet holds for one run from a set of body states. Rebuilt by setBodyStates so a
// teleport starts exactly like a fresh engine (no stale manifolds, warm starts or pair order).
struct BulletWorld {
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<ConeFrictionSolver> solver;
  std::unique_ptr<DynamicsWorld> world;
  std::unique_ptr<btRigidBody> ground;  // the world frame as a constraint partner (never added)
  std::vector<std::unique_ptr<btRigidBody>> bodies;  // (nbody)
  std::vector<std::unique_ptr<btTypedConstraint>> constraints;

  BulletWorld() = default;
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;
  ~BulletWorld() {
    if (world) {
      for (auto it = constraints.rbegin(); it != constraints.rend(); ++it) world->removeConstraint(it->get());
      for (auto it = bodies.rbegin(); it != bodies.rend(); ++it) world->removeRigidBody(it->get());
    }
    world.reset();
    constraints.clear();
    bodies.clear();
  }
};

// [SECTION] the engine -------------------------------------------------------------------------

class BulletEngine final : public PhysicsEngine {
 public:
  BulletEngine(SceneModelPtr model, const PhysicsConfig& config, const BulletEngineOptions& options);
  ~BulletEngine() override { world_.reset(); }

 private:
  void DoSetBodyStates(const std::vector<BodyState>& states) override;
  void DoGetBodyStates(std::vector<BodyState>& states) const override;
  void DoStep(const StepInput& input) override;
  void DoGetContacts(ContactList& contacts) const override;
  EngineCapabilities DoCapabilities() const override { return {}; }

  void build(const std::vector<BodyState>& states);
  void applyStates(const std::vector<BodyState>& states);
  void addJoint(const JointAttachment& a);
  void addWeld(const WeldAttachment& w);
  btRigidBody& partner(int body) const { return body < 0 ? *world_->ground : *world_->bodies[body]; }
  const Pose& X_CB(int body) const {
    static const Pose identity = Pose::Identity();
    return body < 0 ? identity : frames_[body].X_CB;
  }

  Articulation articulation_;
  std::vector<BodyFrame> frames_;            // (nbody)
  ShapeStore shapes_;
  std::vector<BodyShapes> body_shapes_;      // (nbody)
  ContactParameters contact_parameters_;
  PairFilter pair_filter_;
  btDefaultCollisionConfiguration collision_configuration_;
  // Convex-vs-triangle pairs (meshes) without Bullet's tilt-and-retry extra points: a mesh gives
  // a point per triangle anyway, and tilting a triangle reports its tilted normal (and a made-up
  // depth) as the contact's, which throws boxes sideways into the mesh.
  btGjkEpaPenetrationDepthSolver epa_;
  btConvexConvexAlgorithm::CreateFunc triangle_pairs_{&epa_};
  // Primitive-vs-triangle-mesh pairs skip the triangles out of contact reach (mesh_pairs.h).
  BulletEngineOptions options_;
  PrimitiveMeshAlgorithm::CreateFunc primitive_mesh_pairs_{false};
  PrimitiveMeshAlgorithm::CreateFunc mesh_primitive_pairs_{true};
  std::vector<Twist> kinematic_velocity_;    // (nbody) velocity over the last step, kinematic bodies
  std::unique_ptr<BulletWorld> world_;
};

btDefaultCollisionConstructionInfo collisionConstructionInfo() {
  btDefaultCollisionConstructionInfo info;
  // Pools grow from the heap when exhausted; a grasp scene needs a few dozen manifolds.
  info.m_defaultMaxPersistentManifoldPoolSize = 1024;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 1024;
  // Pool elements must hold our algorithm too (Bullet sizes them for its own only).
  info.m_customCollisionAlgorithmMaxElementSize = static_cast<int>(sizeof(PrimitiveMeshAlgorithm));
  return info;
}

BulletEngine::BulletEngine(SceneModelPtr model_ptr, const PhysicsConfig& config, const BulletEngineOptions& options)
    : PhysicsEngine("bullet", std::move(model_ptr), config),
      articulation_(describeArticulation(model())),
      contact_parameters_(model(), config.contact, config.dt),
      pair_filter_(model()),
      collision_configuration_(collisionConstructionInfo()),
      options_(options) {
  checkRepresentable(model());
  // Several contact points per convex pair and step (a box on a face gets its corners at once).
  collision_configuration_.setConvexConvexMultipointIterations(3, 3);
  const SceneModel& m = model();
  const int n = static_cast<int>(m.bodies.size());
  std::vector<bool> concave(n);
  for (int b = 0; b < n; ++b) concave[b] = shapes_.hasConcaveMesh(m.bodies[b]);
  const double margin = config.contact.margin;
  for (int b = 0; b < n; ++b) {
    // Bullet cannot test two triangle BVHs against each other; GImpact can test itself against both.
    ConcaveMesh kind = ConcaveMesh::TriangleBvh;
    if (m.bodies[b].kind == BodyKind::Rigid && concave[b])
      for (int other = 0; other < n; ++other)
        if (concave[other] && m.bodies[other].kind != BodyKind::Fixed && pair_filter_.collides(b, other))
          kind = ConcaveMesh::GImpact;
    frames_.push_back(bodyFrame(m.bodies[b]));
    body_shapes_.push_back(shapes_.makeBodyShapes(m.bodies[b], frames_.back().X_BC, margin, margin, kind));
  }
  kinematic_velocity_.assign(m.bodies.size(), Twist{});
  SimState state = makeInitialState(m);
  build(bodyStatesFromState(m, state));
}

void BulletEngine::build(const std::vector<BodyState>& states) {
  const SceneModel& m = model();
  world_.reset();
  shapes_.resetCaches();
  auto w = std::make_unique<BulletWorld>();
  w->dispatcher = std::make_unique<btCollisionDispatcher>(&collision_configuration_);
  w->dispatcher->setNearCallback(&taggingNearCallback);
  btGImpactCollisionAlgorithm::registerAlgorithm(w->dispatcher.get());
  for (const int convex : {BOX_SHAPE_PROXYTYPE, CYLINDER_SHAPE_PROXYTYPE, CAPSULE_SHAPE_PROXYTYPE, CUSTOM_CONVEX_SHAPE_TYPE}) {
    w->dispatcher->registerCollisionCreateFunc(convex, TRIANGLE_SHAPE_PROXYTYPE, &triangle_pairs_);
    w->dispatcher->registerCollisionCreateFunc(TRIANGLE_SHAPE_PROXYTYPE, convex, &triangle_pairs_);
  }
  if (options_.skip_unreachable_triangles)
    for (const int primitive : {SPHERE_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE, CYLINDER_SHAPE_PROXYTYPE, CAPSULE_SHAPE_PROXYTYPE}) {
      w->dispatcher->registerCollisionCreateFunc(primitive, TRIANGLE_MESH_SHAPE_PROXYTYPE, &primitive_mesh_pairs_);
      w->dispatcher->registerCollisionCreateFunc(TRIANGLE_MESH_SHAPE_PROXYTYPE, primitive, &mesh_primitive_pairs_);
    }
  w->broadphase = std::make_unique<btDbvtBroadphase>();
  w->broadphase->getOverlappingPairCache()->setOverlapFilterCallback(&pair_filter_);
  w->solver = std::make_unique<ConeFrictionSolver>();
  w->world = std::make_unique<DynamicsWorld>(w->dispatcher.get(), w->broadphase.get(), w->solver.get(),
                                             &collision_configuration_, &contact_parameters_);
  btDynamicsWorld& world = *w->world;
  world.setGravity(toBt(m.gravity));
  btContactSolverInfo& solver = world.getSolverInfo();
  solver.m_numIterations = config().solver_iterations;
  solver.m_splitImpulse = 0;  // position correction through the contact spring (ERP/CFM), as in ODE
  solver.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_USE_2_FRICTION_DIRECTIONS;
  solver.m_restitutionVelocityThreshold = config().contact.restitution_threshold;
  solver.m_leastSquaresResidualThreshold = 0;  // always all iterations: same work every step

  w->ground = std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, nullptr));
  world_ = std::move(w);

  for (size_t b = 0; b < m.bodies.size(); ++b) {
    const Body& body = m.bodies[b];
    const bool rigid = body.kind == BodyKind::Rigid;
    btRigidBody::btRigidBodyConstructionInfo info(rigid ? body.mass.mass : 0.0, nullptr, body_shapes_[b].shape,
                                                  toBt(frames_[b].principal_inertia));
    info.m_startWorldTransform = toBt(states[b].X_WB * frames_[b].X_BC);
    auto rb = std::make_unique<btRigidBody>(info);
    rb->setUserIndex(static_cast<int>(b));
    rb->setUserPointer(body_shapes_[b].against_fixed);  // see shapeAgainst
    if (body.kind == BodyKind::Kinematic)
      rb->setCollisionFlags((rb->getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT) |
                            btCollisionObject::CF_KINEMATIC_OBJECT);
    if (body.kind != BodyKind::Fixed) rb->setActivationState(DISABLE_DEACTIVATION);
    world_->world->addRigidBody(rb.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    world_->bodies.push_back(std::move(rb));
  }
  for (const JointAttachment& a : articulation_.joints) addJoint(a);
  for (const WeldAttachment& weld : articulation_.welds) addWeld(weld);
  applyStates(states);
}

void BulletEngine::addJoint(const JointAttachment& a) {
  const Joint& joint = model().joints[a.joint];
  btRigidBody& parent = partner(a.parent_body);
  btRigidBody& child = partner(a.child_body);
  std::unique_ptr<btTypedConstraint> c;
  if (joint.type == JointType::Revolute) {
    // Hinge axis = the frames' z; with the reference frame in A the hinge angle is +q.
    const Pose R = makePose(Vec3::Zero(), frameWithAxis(a.axis_J, 2));
    auto hinge = std::make_unique<btHingeConstraint>(parent, child, toBt(X_CB(a.parent_body) * a.X_PJ * R),
                                                     toBt(X_CB(a.child_body) * R), true);
    if (joint.limits.upper - joint.limits.lower < 2 * kPi - 1e-9) hinge->setLimit(joint.limits.lower, joint.limits.upper);
    c = std::move(hinge);
  } else {
    // Slider axis = the frames' x; position measured in A's frame, so it is +q.
    const Pose R = makePose(Vec3::Zero(), frameWithAxis(a.axis_J, 0));
    auto slider = std::make_unique<btSliderConstraint>(parent, child, toBt(X_CB(a.parent_body) * a.X_PJ * R),
                                                       toBt(X_CB(a.child_body) * R), true);
    slider->setLowerLinLimit(joint.limits.lower);
    slider->setUpperLinLimit(joint.limits.upper);
    slider->setLowerAngLimit(0);
    slider->setUpperAngLimit(0);
    slider->setRestitutionLimLin(0);  // Bullet's default 0.7 makes the stops bounce
    c = std::move(slider);
  }
  world_->world->addConstraint(c.get(), false);  // adjacent bodies are already filtered (PairFilter)
  world_->constraints.push_back(std::move(c));
}

void BulletEngine::addWeld(const WeldAttachment& w) {
  auto c = std::make_unique<btFixedConstraint>(partner(w.parent_body), partner(w.child_body),
                                               toBt(X_CB(w.parent_body) * w.X_PC), toBt(X_CB(w.child_body)));
  world_->world->addConstraint(c.get(), false);
  world_->constraints.push_back(std::move(c));
}

// A teleport rebuilds the world, so what follows does not depend on what came before.
void BulletEngine::DoSetBodyStates(const std::vector<BodyState>& states) { build(states); }

void BulletEngine::applyStates(const std::vector<BodyState>& states) {
  const SceneModel& m = model();
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    btRigidBody& rb = *world_->bodies[b];
    const BodyState& s = states[b];
    const btTransform X_WC = toBt(s.X_WB * frames_[b].X_BC);
    rb.setWorldTransform(X_WC);
    rb.setInterpolationWorldTransform(X_WC);
    if (m.bodies[b].kind == BodyKind::Fixed) continue;
    // Velocity of C from that of B's origin: v_C = v_B + w x (p_C - p_B).
    const Vec3 p_BC_W = s.X_WB.linear() * frames_[b].X_BC.translation();
    const Vec3 v_C = s.V_WB.linear + s.V_WB.angular.cross(p_BC_W);
    rb.setLinearVelocity(toBt(v_C));
    rb.setAngularVelocity(toBt(s.V_WB.angular));
    rb.setInterpolationLinearVelocity(toBt(v_C));
    rb.setInterpolationAngularVelocity(toBt(s.V_WB.angular));
    if (m.bodies[b].kind == BodyKind::Kinematic) kinematic_velocity_[b] = s.V_WB;
  }
}

void BulletEngine::DoGetBodyStates(std::vector<BodyState>& states) const {
  const SceneModel& m = model();
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    const btRigidBody& rb = *world_->bodies[b];
    BodyState& s = states[b];
    const Pose X_WC = toEigen(rb.getWorldTransform());
    s.X_WB = X_WC * frames_[b].X_CB;
    switch (m.bodies[b].kind) {
      case BodyKind::Fixed:
        s.V_WB = Twist{};
        break;
      case BodyKind::Kinematic:
        s.V_WB = kinematic_velocity_[b];
        break;
      case BodyKind::Rigid: {
        const Vec3 w = toEigen(rb.getAngularVelocity());
        // v_B = v_C + w x (p_B - p_C)
        s.V_WB.angular = w;
        s.V_WB.linear = toEigen(rb.getLinearVelocity()) + w.cross(s.X_WB.translation() - X_WC.translation());
        break;
      }
    }
  }
}

void BulletEngine::DoStep(const StepInput& input) {
  const SceneModel& m = model();
  btDiscreteDynamicsWorld& world = *world_->world;
  world.clearForces();
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    btRigidBody& rb = *world_->bodies[b];
    if (m.bodies[b].kind == BodyKind::Rigid) {
      rb.applyCentralForce(toBt(input.force_W[b]));
      rb.applyTorque(toBt(input.torque_W[b]));
    } else if (m.bodies[b].kind == BodyKind::Kinematic) {
      // The solver sees the kinematic body where it is now, moving with the step's velocity; the
      // target pose is applied after the step (consistent with where the velocity takes it).
      const BodyState& t = input.kinematic_target[b];
      rb.setLinearVelocity(toBt(t.V_WB.linear));
      rb.setAngularVelocity(toBt(t.V_WB.angular));
    }
  }
  const double dt = config().dt;
  // maxSubSteps = 0: exactly one internal step of dt (no accumulator, no interpolation).
  world.stepSimulation(dt, 0, dt);
  world.clearForces();
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    if (m.bodies[b].kind != BodyKind::Kinematic) continue;
    btRigidBody& rb = *world_->bodies[b];
    const BodyState& t = input.kinematic_target[b];
    const btTransform X_WC = toBt(t.X_WB);  // C = B for kinematic bodies
    rb.setWorldTransform(X_WC);
    rb.setInterpolationWorldTransform(X_WC);
    kinematic_velocity_[b] = t.V_WB;
  }
}

void BulletEngine::DoGetContacts(ContactList& contacts) const {
  const double dt = config().dt;
  btCollisionDispatcher& dispatcher = *world_->dispatcher;
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(i);
    const int body0 = manifold->getBody0()->getUserIndex(), body1 = manifold->getBody1()->getUserIndex();
    for (int k = 0; k < manifold->getNumContacts(); ++k) {
      const btManifoldPoint& cp = manifold->getContactPoint(k);
      Contact c;
      c.body_a = body0;
      c.body_b = body1;
      c.geom_a = pointGeometry(cp, 0);
      c.geom_b = pointGeometry(cp, 1);
      c.p_W = 0.5 * (toEigen(cp.getPositionWorldOnA()) + toEigen(cp.getPositionWorldOnB()));
      // Bullet's normal points from B to A; ours from a to b. The solver's impulses act on A
      // along +normalOnB (normal) and +lateralFrictionDir (friction); on B the opposite.
      c.n_W = -toEigen(cp.m_normalWorldOnB);
      c.depth = std::max(0.0, -cp.getDistance());  // 0 for points within the contact distance
      c.normal_force = std::max(0.0, cp.getAppliedImpulse() / dt);
      c.friction_W = -(cp.m_appliedImpulseLateral1 * toEigen(cp.m_lateralFrictionDir1) +
                       cp.m_appliedImpulseLateral2 * toEigen(cp.m_lateralFrictionDir2)) /
                     dt;
      contacts.push_back(c);
    }
  }
}

}  // namespace

// [SECTION] factory ----------------------------------------------------------------------------

std::unique_ptr<PhysicsEngine> bullet_detail::makeBulletEngine(SceneModelPtr model, const PhysicsConfig& config,
                                                               const BulletEngineOptions& options) {
  config.validate();
  return std::make_unique<BulletEngine>(std::move(model), config, options);
}

namespace {

std::unique_ptr<PhysicsEngine> makeDefaultBulletEngine(SceneModelPtr model, const PhysicsConfig& config) {
  return bullet_detail::makeBulletEngine(std::move(model), config, {});
}

// Makes "bullet" available to createPhysicsEngine() wherever this library is linked.
const EngineRegistrar kBulletRegistrar("bullet", &makeDefaultBulletEngine);

}  // namespace

}  // namespace graspsim
