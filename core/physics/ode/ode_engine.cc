#include "core/physics/ode/ode_engine.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/kinematics/forward.h"
#include "core/physics/engine_registry.h"
#include "core/physics/ode/ode_runtime.h"
#include "core/physics/principal_frame.h"

namespace graspsim {

namespace {

// Beyond these a body has blown up; passing such numbers on would let ODE overflow into NaN,
// which it answers with abort(). The layer above reports the failure from the NaN states.
constexpr double kMaxCoordinate = 1e6;  // [m], [m/s], [rad/s]
constexpr double kMaxWrench = 1e15;     // [N], [N m]

bool sane(const Vec3& v, double bound) { return v.allFinite() && v.cwiseAbs().maxCoeff() <= bound; }
bool sane(const BodyState& s) {
  return sane(s.X_WB.translation(), kMaxCoordinate) && s.X_WB.linear().allFinite() &&
         sane(s.V_WB.linear, kMaxCoordinate) && sane(s.V_WB.angular, kMaxCoordinate);
}

Vec3 toVec3(const dReal* v) { return Vec3(v[0], v[1], v[2]); }

// Unit quaternion of a rotation matrix, false if it is not close enough to a rotation to have one.
bool toOdeQuaternion(const Mat3& R, dQuaternion q) {
  Quat e(R);
  const double n = e.norm();
  if (!std::isfinite(n) || n < 0.5) return false;
  e.coeffs() /= n;
  q[0] = e.w();
  q[1] = e.x();
  q[2] = e.y();
  q[3] = e.z();
  return true;
}

Pose poseOfOdeBody(dBodyID b) {
  const dReal* q = dBodyGetQuaternion(b);
  Pose X = Pose::Identity();
  X.linear() = Quat(q[0], q[1], q[2], q[3]).toRotationMatrix();
  X.translation() = toVec3(dBodyGetPosition(b));
  return X;
}

BodyState nanState() {
  BodyState s;
  s.X_WB.matrix().setConstant(std::numeric_limits<double>::quiet_NaN());
  s.V_WB.linear.setConstant(std::numeric_limits<double>::quiet_NaN());
  s.V_WB.angular.setConstant(std::numeric_limits<double>::quiet_NaN());
  return s;
}

// Category bits: rigid geoms collide with everything, the others only with rigid geoms.
constexpr unsigned long kRigidBit = 1, kStaticBit = 2;

}  // namespace

void OdeWorld::create() {
  world = dWorldCreate();
  space = dSimpleSpaceCreate(nullptr);
  contact_group = dJointGroupCreate(0);
}

void OdeWorld::destroy() {
  if (contact_group) dJointGroupDestroy(contact_group);
  if (space) dSpaceDestroy(space);  // destroys its geoms (cleanup mode is on by default)
  if (world) dWorldDestroy(world);  // and its bodies and joints
  leak();
}

OdeEngine::OdeEngine(SceneModelPtr model, const PhysicsConfig& config)
    : PhysicsEngine("ode", std::move(model), config), contacts_(this->model(), config), seed_(config.seed) {
  ensureOdeForThisThread();
  const OdeErrorScope errors;
  const auto lock = lockOdeCollision();  // trimesh data and geoms are built here
  try {
    build();
  } catch (...) {
    ode_.destroy();  // now, under the lock, rather than in the member destructors
    meshes_.clear();
    throw;
  }
}

void OdeEngine::build() {
  ode_.create();
  configureWorld();
  const std::vector<Pose> X_WB_zero = zeroConfigurationPoses(model());
  createBodies(X_WB_zero);
  std::vector<dBodyID> ids;
  for (const OdeBody& b : bodies_) ids.push_back(b.id);
  joints_ = createOdeJoints(ode_.world, model(), describeArticulation(model()), ids, X_WB_zero);
  for (size_t j = 0; j < joints_.size(); ++j) {
    bodies_[joints_[j].child_body].joints.push_back(static_cast<int>(j));
    if (joints_[j].parent_body >= 0) bodies_[joints_[j].parent_body].joints.push_back(static_cast<int>(j));
  }
}

OdeEngine::~OdeEngine() {
  ensureOdeForThisThread();
  const auto lock = lockOdeCollision(!meshes_.empty());
  if (failed_) ode_.leak();  // leaked geoms still point at the mesh data but are never used
  ode_.destroy();
  meshes_.clear();
}

void OdeEngine::configureWorld() {
  const Vec3& g = model().gravity;
  dWorldSetGravity(ode_.world, g.x(), g.y(), g.z());
  dWorldSetQuickStepNumIterations(ode_.world, config().solver_iterations);
  // Joints (not contacts, which set their own): stiff, correcting 20% of drift per step.
  dWorldSetERP(ode_.world, 0.2);
  dWorldSetCFM(ode_.world, 1e-10);
  dWorldSetContactSurfaceLayer(ode_.world, 0);
  dWorldSetAutoDisableFlag(ode_.world, 0);
}

void OdeEngine::createBodies(const std::vector<Pose>& X_WB_zero) {
  const SceneModel& m = model();
  bodies_.resize(m.bodies.size());
  contact_bodies_.resize(m.bodies.size());
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    const Body& body = m.bodies[i];
    OdeBody& ob = bodies_[i];
    ob.kind = body.kind;
    if (body.kind == BodyKind::Rigid) {
      if (!(std::isfinite(body.mass.mass) && body.mass.mass > 0))
        throw InputError(body.loc, "rigid body '" + body.name + "' needs a mass > 0 for the ODE engine");
      const PrincipalFrame pf = principalFrame(body.mass);
      dMass mass;
      dMassSetParameters(&mass, body.mass.mass, 0, 0, 0, pf.moments.x(), pf.moments.y(), pf.moments.z(), 0, 0, 0);
      if (!dMassCheck(&mass))
        throw InputError(body.loc, "rigid body '" + body.name + "' has an inertia the ODE engine rejects");
      ob.id = dBodyCreate(ode_.world);
      dBodySetMass(ob.id, &mass);
      ob.X_BC = pf.X_BC;
      ob.moments = pf.moments;
      ob.mass = body.mass.mass;
    } else if (body.kind == BodyKind::Kinematic) {
      ob.id = dBodyCreate(ode_.world);
      dBodySetKinematic(ob.id);
    } else {
      ob.X_WB_fixed = X_WB_zero[i];
    }
    if (ob.id) setOdeState(static_cast<int>(i), BodyState{X_WB_zero[i], Twist{}});
    createGeoms(static_cast<int>(i), X_WB_zero[i]);
    ContactBody& cb = contact_bodies_[i];
    cb.rigid = body.kind == BodyKind::Rigid;
    cb.mass = ob.mass;
    cb.parent = m.parentBody(static_cast<int>(i));
  }
}

void OdeEngine::createGeoms(int b, const Pose& X_WB_zero) {
  const Body& body = model().bodies[b];
  OdeBody& ob = bodies_[b];
  for (size_t k = 0; k < body.geometries.size(); ++k) {
    const Geometry& geom = body.geometries[k];
    const dGeomID g = createOdeGeom(body, geom, meshes_);
    dSpaceAdd(ode_.space, g);
    dGeomSetData(g, reinterpret_cast<void*>(static_cast<std::intptr_t>(tags_.size())));
    tags_.push_back({b, static_cast<int>(k), geom.material});
    const bool rigid = body.kind == BodyKind::Rigid;
    dGeomSetCategoryBits(g, rigid ? kRigidBit : kStaticBit);
    dGeomSetCollideBits(g, rigid ? kRigidBit | kStaticBit : kRigidBit);
    dQuaternion q;
    if (ob.id) {
      const Pose X_CG = ob.X_BC.inverse() * geom.X_BG;
      dGeomSetBody(g, ob.id);
      dGeomSetOffsetPosition(g, X_CG.translation().x(), X_CG.translation().y(), X_CG.translation().z());
      toOdeQuaternion(X_CG.linear(), q);
      dGeomSetOffsetQuaternion(g, q);
    } else {
      const Pose X_WG = X_WB_zero * geom.X_BG;
      dGeomSetPosition(g, X_WG.translation().x(), X_WG.translation().y(), X_WG.translation().z());
      toOdeQuaternion(X_WG.linear(), q);
      dGeomSetQuaternion(g, q);
    }
    ob.geoms.push_back(g);
  }
}

void OdeEngine::setOdeState(int b, const BodyState& s) {
  const OdeBody& ob = bodies_[b];
  Pose X_WC;
  Vec3 v_WC;
  comFromBody(ob.X_BC, s, X_WC, v_WC);
  dQuaternion q;
  if (!toOdeQuaternion(X_WC.linear(), q)) {
    setValid(b, false);
    return;
  }
  dBodySetPosition(ob.id, X_WC.translation().x(), X_WC.translation().y(), X_WC.translation().z());
  dBodySetQuaternion(ob.id, q);
  dBodySetLinearVel(ob.id, v_WC.x(), v_WC.y(), v_WC.z());
  dBodySetAngularVel(ob.id, s.V_WB.angular.x(), s.V_WB.angular.y(), s.V_WB.angular.z());
}

void OdeEngine::DoSetBodyStates(const std::vector<BodyState>& states) {
  ensureOdeForThisThread();
  if (failed_) return;
  const OdeErrorScope errors;
  for (size_t b = 0; b < bodies_.size(); ++b) {
    if (!bodies_[b].id) continue;  // fixed bodies do not move
    const bool ok = sane(states[b]);
    setValid(static_cast<int>(b), ok);
    if (ok) setOdeState(static_cast<int>(b), states[b]);
  }
}

void OdeEngine::DoGetBodyStates(std::vector<BodyState>& states) const {
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const OdeBody& ob = bodies_[b];
    if (failed_ || !ob.valid) {
      states[b] = nanState();
    } else if (!ob.id) {
      states[b] = BodyState{ob.X_WB_fixed, Twist{}};
    } else {
      states[b] = bodyFromCom(ob.X_BC, poseOfOdeBody(ob.id), toVec3(dBodyGetLinearVel(ob.id)),
                              toVec3(dBodyGetAngularVel(ob.id)));
    }
  }
}

void OdeEngine::setValid(int b, bool valid) {
  OdeBody& ob = bodies_[b];
  if (ob.valid == valid || !ob.id) return;
  ob.valid = valid;
  if (valid) dBodyEnable(ob.id);
  else dBodyDisable(ob.id);
  for (dGeomID g : ob.geoms) {
    if (valid) dGeomEnable(g);
    else dGeomDisable(g);
  }
  // A joint works only while both its ends do; otherwise ODE would pull the other body along.
  for (int j : ob.joints) {
    const OdeJoint& joint = joints_[j];
    const bool both = bodies_[joint.child_body].valid && (joint.parent_body < 0 || bodies_[joint.parent_body].valid);
    if (both) dJointEnable(joint.id);
    else dJointDisable(joint.id);
  }
}

void OdeEngine::applyInputs(const StepInput& input) {
  for (size_t b = 0; b < bodies_.size(); ++b) {
    OdeBody& ob = bodies_[b];
    if (!ob.id || !ob.valid) continue;
    if (ob.kind == BodyKind::Rigid) {
      if (!sane(input.force_W[b], kMaxWrench) || !sane(input.torque_W[b], kMaxWrench)) {
        setValid(static_cast<int>(b), false);
        continue;
      }
      dBodyAddForce(ob.id, input.force_W[b].x(), input.force_W[b].y(), input.force_W[b].z());
      dBodyAddTorque(ob.id, input.torque_W[b].x(), input.torque_W[b].y(), input.torque_W[b].z());
    } else {
      // Kinematic: moves with the velocity over the step; contacts see it. The pose is set
      // exactly to the target after the step.
      const BodyState& t = input.kinematic_target[b];
      dQuaternion unused;
      if (!sane(t) || !toOdeQuaternion(t.X_WB.linear(), unused)) {
        setValid(static_cast<int>(b), false);
        continue;
      }
      dBodySetLinearVel(ob.id, t.V_WB.linear.x(), t.V_WB.linear.y(), t.V_WB.linear.z());
      dBodySetAngularVel(ob.id, t.V_WB.angular.x(), t.V_WB.angular.y(), t.V_WB.angular.z());
    }
  }
}

void OdeEngine::predictMotion(const StepInput& input) {
  const double dt = config().dt;
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const OdeBody& ob = bodies_[b];
    ContactBody& cb = contact_bodies_[b];
    if (!ob.id || !ob.valid) continue;
    cb.p_WC = toVec3(dBodyGetPosition(ob.id));
    cb.v_WC = toVec3(dBodyGetLinearVel(ob.id));
    cb.w_W = toVec3(dBodyGetAngularVel(ob.id));
    if (ob.kind != BodyKind::Rigid) continue;
    cb.v_WC += dt * (input.force_W[b] / ob.mass + model().gravity);
    const Mat3 R = poseOfOdeBody(ob.id).linear();
    cb.w_W += dt * (R * (R.transpose() * input.torque_W[b]).cwiseQuotient(ob.moments));
  }
}

void OdeEngine::placeKinematicBodies(const StepInput& input) {
  for (size_t b = 0; b < bodies_.size(); ++b)
    if (bodies_[b].kind == BodyKind::Kinematic && bodies_[b].valid)
      setOdeState(static_cast<int>(b), input.kinematic_target[b]);
}

void OdeEngine::checkRigidStates() {
  BodyState s;
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const OdeBody& ob = bodies_[b];
    if (ob.kind != BodyKind::Rigid || !ob.valid) continue;
    s.X_WB.translation() = toVec3(dBodyGetPosition(ob.id));
    s.V_WB.linear = toVec3(dBodyGetLinearVel(ob.id));
    s.V_WB.angular = toVec3(dBodyGetAngularVel(ob.id));
    if (!sane(s)) setValid(static_cast<int>(b), false);
  }
}

void OdeEngine::DoStep(const StepInput& input) {
  ensureOdeForThisThread();
  if (failed_) return;
  try {
    const OdeErrorScope errors;
    applyInputs(input);
    predictMotion(input);
    {
      const auto lock = lockOdeCollision(!meshes_.empty());
      dJointGroupEmpty(ode_.contact_group);
      contacts_.generate(ode_.world, ode_.space, ode_.contact_group, contact_bodies_, tags_);
    }
    quickStepWithSeed(ode_.world, config().dt, seed_);
    placeKinematicBodies(input);
    checkRigidStates();
  } catch (const OdeFailure&) {
    failed_ = true;  // the world may be half-stepped; it is never stepped again
  }
}

void OdeEngine::DoGetContacts(ContactList& contacts) const {
  if (!failed_) contacts_.read(contacts);
}

EngineCapabilities OdeEngine::DoCapabilities() const {
  EngineCapabilities c;
  c.joint_limits = true;
  c.kinematic_bodies = true;
  c.contact_forces = true;
  c.deterministic = true;
  return c;
}

namespace {

std::unique_ptr<PhysicsEngine> makeOdeEngine(SceneModelPtr model, const PhysicsConfig& config) {
  return std::make_unique<OdeEngine>(std::move(model), config);
}

// Makes "ode" available to createPhysicsEngine() wherever this library is linked.
const EngineRegistrar kOdeRegistrar("ode", &makeOdeEngine);

}  // namespace

}  // namespace graspsim
