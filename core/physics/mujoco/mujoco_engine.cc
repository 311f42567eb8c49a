#include "core/physics/mujoco/mujoco_engine.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/physics/engine_registry.h"
#include "core/physics/mujoco/mujoco_contacts.h"
#include "core/physics/principal_frame.h"

namespace graspsim {

namespace {

// Beyond these a body has blown up ([m], [m/s], [rad/s]; [N], [N m]); MuJoCo itself would only
// notice at 1e10 and then reset the whole mjData. The layer above reports the NaN states.
constexpr double kMaxCoordinate = 1e6;
constexpr double kMaxWrench = 1e15;

// MuJoCo's warnings that mean it reset the mjData (qpos0, zero velocity) to get rid of a bad number.
constexpr int kResetWarnings[] = {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC};

bool within(const Vec3& v, double bound) { return v.allFinite() && v.cwiseAbs().maxCoeff() <= bound; }

bool saneState(const BodyState& s) {
  const double n = Quat(s.X_WB.linear()).norm();
  return within(s.X_WB.translation(), kMaxCoordinate) && s.X_WB.linear().allFinite() && std::isfinite(n) &&
         n > 0.5 && within(s.V_WB.linear, kMaxCoordinate) && within(s.V_WB.angular, kMaxCoordinate);
}

BodyState notANumber() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BodyState s;
  s.X_WB.matrix().fill(nan);
  s.V_WB.linear.fill(nan);
  s.V_WB.angular.fill(nan);
  return s;
}

Vec3 vec3(const mjtNum* v) { return Vec3(v[0], v[1], v[2]); }
void put(mjtNum* dst, const Vec3& v) { dst[0] = v.x(), dst[1] = v.y(), dst[2] = v.z(); }

// A free joint's coordinates: position of C, its orientation (w, x, y, z); velocities: C's in
// world axes, the angular velocity in C's axes.
void setFreeJoint(mjtNum* qpos, mjtNum* qvel, const Pose& X_WC, const Vec3& v_WC, const Vec3& w_W) {
  const Quat q = Quat(X_WC.linear()).normalized();
  put(qpos, X_WC.translation());
  qpos[3] = q.w(), qpos[4] = q.x(), qpos[5] = q.y(), qpos[6] = q.z();
  put(qvel, v_WC);
  put(qvel + 3, q.toRotationMatrix().transpose() * w_W);
}

Pose poseOf(const mjtNum* p, const mjtNum* quat) {
  Pose X = Pose::Identity();
  X.linear() = Quat(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  X.translation() = vec3(p);
  return X;
}

}  // namespace

MujocoEngine::MujocoEngine(SceneModelPtr model, const PhysicsConfig& config)
    : PhysicsEngine("mujoco", std::move(model), config), layout_(planMujocoLayout(this->model(), config)) {
  mj_model_ = loadMujocoModel(writeMjcf(this->model(), config, layout_), this->model());
  const MujocoErrorScope errors;
  mj_data_.reset(mj_makeData(mj_model_.get()));
  findIds();
  const size_t n = this->model().bodies.size();
  kinematic_.resize(n);
  for (size_t b = 0; b < n; ++b) kinematic_[b] = BodyState{layout_.X_WB_zero[b], Twist{}};
  poisoned_.assign(n, 0);
  qpos_before_.resize(mj_model_->nq);
  qvel_before_.resize(mj_model_->nv);
  qvel_forward_.resize(mj_model_->nv);
  wrench_.assign(6 * mj_model_->nbody, 0.0);
  spatial_.assign(6 * mj_model_->nbody, 0.0);
  forwardGuarded();
}

void MujocoEngine::findIds() {
  const mjModel* m = mj_model_.get();
  const SceneModel& sm = model();
  ids_.resize(sm.bodies.size());
  geom_origin_.resize(m->ngeom);
  for (size_t b = 0; b < sm.bodies.size(); ++b) {
    MjBodyIds& id = ids_[b];
    id.body = mj_name2id(m, mjOBJ_BODY, mjBodyName(static_cast<int>(b)).c_str());
    GRASPSIM_CHECK(id.body >= 0, "MuJoCo model lacks a body of the scene");
    for (int i = id.body; i > 0 && !id.moves; i = m->body_parentid[i]) id.moves = m->body_dofnum[i] > 0;
    if (m->body_jntnum[id.body] > 0) {
      const int j = m->body_jntadr[id.body];
      const bool free = m->jnt_type[j] == mjJNT_FREE;
      id.qpos = m->jnt_qposadr[j];
      id.dof = m->jnt_dofadr[j];
      id.nq = free ? 7 : 1;
      id.nv = free ? 6 : 1;
    }
    for (size_t k = 0; k < sm.bodies[b].geometries.size(); ++k) {
      const int pieces = static_cast<int>(layout_.bodies[b].pieces[k].size());  // 0: the geometry is one geom
      for (int i = pieces > 0 ? 0 : -1; i < pieces; ++i) {
        const int g = mj_name2id(m, mjOBJ_GEOM, mjGeomName(static_cast<int>(b), static_cast<int>(k), i).c_str());
        GRASPSIM_CHECK(g >= 0, "MuJoCo model lacks a geometry of the scene");
        geom_origin_[g] = {static_cast<int>(b), static_cast<int>(k)};
      }
      if (layout_.bodies[b].box_hull[k]) {  // its hull twin's contacts are the box's
        const int g = mj_name2id(m, mjOBJ_GEOM, mjGeomName(static_cast<int>(b), static_cast<int>(k), kBoxHull).c_str());
        GRASPSIM_CHECK(g >= 0, "MuJoCo model lacks a box's hull twin");
        geom_origin_[g] = {static_cast<int>(b), static_cast<int>(k)};
      }
    }
  }
}

// Sets body b's own coordinates from its state (and, for a jointed body, its parent's); false
// when the state is not sane. Static and welded bodies follow their parents.
bool MujocoEngine::setBodyState(int b, const BodyState& s, const std::vector<BodyState>& all) {
  const MjBodyPlan& p = layout_.bodies[b];
  mjData* d = mj_data_.get();
  const bool kinematic = model().bodies[b].kind == BodyKind::Kinematic;
  if (p.mount == MjMount::Static || p.mount == MjMount::Welded) {
    if (kinematic && saneState(s)) kinematic_[b] = s;
    return true;
  }
  if (!saneState(s)) return false;
  if (p.mount == MjMount::Free) {
    Pose X_WC;
    Vec3 v_WC;
    comFromBody(p.X_BC, s, X_WC, v_WC);
    setFreeJoint(d->qpos + ids_[b].qpos, d->qvel + ids_[b].dof, X_WC, v_WC, s.V_WB.angular);
    if (kinematic) kinematic_[b] = s;
    return true;
  }
  const JointAttachment& a = layout_.articulation.joints[p.attachment];
  const BodyState parent = a.parent_body < 0 ? BodyState{} : all[a.parent_body];
  const double q = jointPositionFromPoses(model(), a, parent.X_WB, s.X_WB);
  const double qd = jointVelocityFromTwists(model(), a, parent.X_WB, parent.V_WB.angular, parent.V_WB.linear, s.X_WB,
                                            s.V_WB.angular, s.V_WB.linear);
  if (!std::isfinite(q) || !std::isfinite(qd)) return false;
  d->qpos[ids_[b].qpos] = q;
  d->qvel[ids_[b].dof] = qd;
  return true;
}

void MujocoEngine::DoSetBodyStates(const std::vector<BodyState>& states) {
  if (failed_) return;
  const MujocoErrorScope errors;
  // From scratch, like a fresh engine: no warm start, no contacts, no time of the previous run.
  mj_resetData(mj_model_.get(), mj_data_.get());
  poisoned_.assign(poisoned_.size(), 0);
  for (int b : treeOrder(layout_))
    if (!poisoned_[b] && !setBodyState(b, states[b], states)) poison(b);
  contacts_.clear();
  forwardGuarded();
}

BodyState MujocoEngine::bodyState(int b) const {
  const MjBodyPlan& p = layout_.bodies[b];
  const mjData* d = mj_data_.get();
  if (model().bodies[b].kind == BodyKind::Kinematic) return kinematic_[b];
  if (p.mount == MjMount::Static) return BodyState{layout_.X_WB_zero[b], Twist{}};
  if (p.mount == MjMount::Free) {
    const mjtNum* q = d->qpos + ids_[b].qpos;
    const mjtNum* v = d->qvel + ids_[b].dof;
    const Pose X_WC = poseOf(q, q + 3);
    return bodyFromCom(p.X_BC, X_WC, vec3(v), X_WC.linear() * vec3(v + 3));
  }
  const int id = ids_[b].body;
  mjtNum rot_lin[6];  // angular, then linear velocity of C's origin, world axes
  mj_objectVelocity(mj_model_.get(), d, mjOBJ_BODY, id, rot_lin, 0);
  return bodyFromCom(p.X_BC, poseOf(d->xpos + 3 * id, d->xquat + 4 * id), vec3(rot_lin + 3), vec3(rot_lin));
}

void MujocoEngine::DoGetBodyStates(std::vector<BodyState>& states) const {
  for (size_t b = 0; b < states.size(); ++b)
    states[b] = failed_ || poisoned_[b] ? notANumber() : bodyState(static_cast<int>(b));
}

void MujocoEngine::poison(int b) {
  std::vector<int> stack{b};
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    poisoned_[i] = 1;
    stack.insert(stack.end(), layout_.bodies[i].children.begin(), layout_.bodies[i].children.end());
  }
}

// Wrenches of rigid bodies at their COM (C's origin); kinematic bodies move with their target
// velocity, their weight cancelled. The wrenches become generalised forces (applyWrenches).
void MujocoEngine::applyInputs(const StepInput& input) {
  mjData* d = mj_data_.get();
  std::fill(wrench_.begin(), wrench_.end(), 0.0);
  for (size_t b = 0; b < ids_.size(); ++b) {
    mjtNum* w = wrench_.data() + 6 * ids_[b].body;  // force, torque at the COM, world axes
    const BodyKind kind = model().bodies[b].kind;
    if (kind == BodyKind::Rigid && !poisoned_[b]) {
      if (!within(input.force_W[b], kMaxWrench) || !within(input.torque_W[b], kMaxWrench)) {
        poison(static_cast<int>(b));
        continue;
      }
      put(w, input.force_W[b]);
      put(w + 3, input.torque_W[b]);
    } else if (kind == BodyKind::Kinematic && !poisoned_[b]) {
      const BodyState& t = input.kinematic_target[b];
      if (!saneState(t)) {
        poison(static_cast<int>(b));
        continue;
      }
      if (ids_[b].nv > 0) {  // its own free joint; a nested one moves with the body it is nested in
        const mjtNum* q = d->qpos + ids_[b].qpos + 3;
        put(d->qvel + ids_[b].dof, t.V_WB.linear);
        put(d->qvel + ids_[b].dof + 3, poseOf(q - 3, q).linear().transpose() * t.V_WB.angular);
      }
      if (ids_[b].moves) put(w, -kKinematicMass * model().gravity);  // a static one has no weight to carry
    }
  }
  applyWrenches();
}

// qfrc_applied = Σ J_bᵀ w_b over the bodies' wrenches, as MuJoCo's xfrc_applied would give, but in
// one pass over the tree instead of a Jacobian per body: each wrench as a spatial force about its
// tree's reference point (subtree_com of the root, where cdof is expressed), summed from the
// leaves up, then projected on each dof's motion axis (cdof · force). Needs the first half step's
// kinematics (forwardToNextStep), which is current here.
void MujocoEngine::applyWrenches() {
  const mjModel* m = mj_model_.get();
  mjData* d = mj_data_.get();
  for (int i = 1; i < m->nbody; ++i) {
    mjtNum* w = wrench_.data() + 6 * i;
    const Vec3 f(w[0], w[1], w[2]);
    const Vec3 r = vec3(d->xipos + 3 * i) - vec3(d->subtree_com + 3 * m->body_rootid[i]);
    put(spatial_.data() + 6 * i, Vec3(w[3], w[4], w[5]) + r.cross(f));  // torque about the point, then force
    put(spatial_.data() + 6 * i + 3, f);
  }
  for (int i = m->nbody - 1; i > 0; --i) {
    const int parent = m->body_parentid[i];
    if (parent > 0) mju_addTo(spatial_.data() + 6 * parent, spatial_.data() + 6 * i, 6);
  }
  for (int j = 0; j < m->nv; ++j) d->qfrc_applied[j] = mju_dot(d->cdof + 6 * j, spatial_.data() + 6 * m->dof_bodyid[j], 6);
}

// Poisoned bodies stand still: no velocity or wrench into the step, their coordinates as before
// it afterwards.
void MujocoEngine::freezePoisoned(bool after_step) {
  mjData* d = mj_data_.get();
  for (size_t b = 0; b < ids_.size(); ++b) {
    if (!poisoned_[b]) continue;
    const MjBodyIds& id = ids_[b];
    for (int k = 0; k < id.nv; ++k) d->qvel[id.dof + k] = d->qfrc_applied[id.dof + k] = 0;
    if (after_step)
      for (int k = 0; k < id.nq; ++k) d->qpos[id.qpos + k] = qpos_before_[id.qpos + k];
  }
}

void MujocoEngine::placeKinematicBodies(const StepInput& input) {
  mjData* d = mj_data_.get();
  for (size_t b = 0; b < ids_.size(); ++b) {
    if (model().bodies[b].kind != BodyKind::Kinematic || poisoned_[b]) continue;
    const BodyState& t = input.kinematic_target[b];
    if (ids_[b].nv > 0) setFreeJoint(d->qpos + ids_[b].qpos, d->qvel + ids_[b].dof, t.X_WB, t.V_WB.linear, t.V_WB.angular);
    kinematic_[b] = t;
  }
}

// MuJoCo answers a bad number by resetting the whole mjData and counting a warning: that step is
// undone for every body (their states at its start are restored) and the body whose coordinate
// was bad is poisoned; true then. Too many contacts for the contact buffer is reported, once per
// engine.
bool MujocoEngine::checkWarnings() {
  const mjModel* m = mj_model_.get();
  mjData* d = mj_data_.get();
  bool reset = false;
  for (int w : kResetWarnings) {
    if (d->warning[w].number == 0) continue;
    const int info = d->warning[w].lastinfo;  // the bad qpos (BADQPOS) or dof (the others) index
    const bool by_qpos = w == mjWARN_BADQPOS;
    for (size_t b = 0; b < ids_.size(); ++b) {
      const int start = by_qpos ? ids_[b].qpos : ids_[b].dof, count = by_qpos ? ids_[b].nq : ids_[b].nv;
      if (start >= 0 && info >= start && info < start + count) poison(static_cast<int>(b));
    }
    mju_copy(d->qpos, qpos_before_.data(), m->nq);
    mju_copy(d->qvel, qvel_before_.data(), m->nv);
    d->warning[w].number = 0;
    reset = true;
  }
  for (int w : {mjWARN_CONTACTFULL, mjWARN_CNSTRFULL}) {
    if (d->warning[w].number > 0 && warnings_[w]++ == 0)
      std::fprintf(stderr, "mujoco engine: %s; contacts beyond the buffer are dropped\n", mju_warningText(w, d->warning[w].lastinfo));
    d->warning[w].number = 0;
  }
  return reset;
}

void MujocoEngine::checkRigidStates() {
  const mjData* d = mj_data_.get();
  for (size_t b = 0; b < ids_.size(); ++b) {
    const MjBodyIds& id = ids_[b];
    if (model().bodies[b].kind != BodyKind::Rigid || poisoned_[b] || id.nv == 0) continue;
    bool ok = true;
    for (int k = 0; k < id.nq; ++k) ok = ok && std::isfinite(d->qpos[id.qpos + k]) && std::abs(d->qpos[id.qpos + k]) <= kMaxCoordinate;
    for (int k = 0; k < id.nv; ++k) ok = ok && std::isfinite(d->qvel[id.dof + k]) && std::abs(d->qvel[id.dof + k]) <= kMaxCoordinate;
    if (!ok) poison(static_cast<int>(b));
  }
}

// The first half of MuJoCo's next step for the current qpos/qvel (mj_step1: kinematics, collision,
// constraints, velocity terms). It gives every MuJoCo body frame's pose and velocity the states
// are read from (mj_step leaves them at the start of the step), and the next step then only does
// the second half (mj_step2), so the tree's kinematics are computed once per step, not twice.
// MuJoCo's checks of the coordinates run here; if they reset the data, the state of the step's
// start is restored (checkWarnings) and the half step is redone on it.
void MujocoEngine::forwardToNextStep() {
  mj_step1(mj_model_.get(), mj_data_.get());
  if (checkWarnings()) mj_step1(mj_model_.get(), mj_data_.get());
  mju_copy(qvel_forward_.data(), mj_data_->qvel, mj_model_->nv);
}

void MujocoEngine::forwardGuarded() {
  if (failed_) return;
  try {
    const MujocoErrorScope errors;
    mju_copy(qpos_before_.data(), mj_data_->qpos, mj_model_->nq);  // what a reset by MuJoCo's checks restores
    mju_copy(qvel_before_.data(), mj_data_->qvel, mj_model_->nv);
    forwardToNextStep();
  } catch (const MujocoFailure& e) {
    fail(e);
  }
}

void MujocoEngine::fail(const MujocoFailure& e) {
  failed_ = true;  // the mjData may be half-stepped; it is never stepped again
  contacts_.clear();
  std::fprintf(stderr, "mujoco engine: %s; every state is NaN from now on\n", e.what());
}

// The second half of the step. The velocity terms of the first half are redone when the inputs
// changed a velocity since (a kinematic body's new target velocity, a poisoned body frozen):
// mj_fwdVelocity depends on positions and velocities only, so the step equals mj_step's.
void MujocoEngine::finishStep() {
  const mjModel* m = mj_model_.get();
  mjData* d = mj_data_.get();
  if (!std::equal(qvel_forward_.begin(), qvel_forward_.end(), d->qvel)) mj_fwdVelocity(m, d);
  mj_step2(m, d);
}

void MujocoEngine::DoStep(const StepInput& input) {
  if (failed_) return;
  mjData* d = mj_data_.get();
  try {
    const MujocoErrorScope errors;
    mju_copy(qpos_before_.data(), d->qpos, mj_model_->nq);
    mju_copy(qvel_before_.data(), d->qvel, mj_model_->nv);
    applyInputs(input);
    freezePoisoned(false);
    finishStep();
    checkWarnings();
    checkRigidStates();
    freezePoisoned(true);
    placeKinematicBodies(input);
    // The step's contacts and forces, before the next half step replaces them.
    contacts_.clear();
    readMujocoContacts(mj_model_.get(), d, geom_origin_, contacts_);
    forwardToNextStep();
  } catch (const MujocoFailure& e) {
    fail(e);
  }
}

void MujocoEngine::DoGetContacts(ContactList& contacts) const {
  if (!failed_) contacts.insert(contacts.end(), contacts_.begin(), contacts_.end());
}

EngineCapabilities MujocoEngine::DoCapabilities() const {
  EngineCapabilities c;
  c.joint_limits = true;
  c.kinematic_bodies = true;
  c.contact_forces = true;
  c.deterministic = true;
  return c;
}

namespace {

std::unique_ptr<PhysicsEngine> makeMujocoEngine(SceneModelPtr model, const PhysicsConfig& config) {
  return std::make_unique<MujocoEngine>(std::move(model), config);
}

// Makes "mujoco" available to createPhysicsEngine() wherever this library is linked.
const EngineRegistrar kMujocoRegistrar("mujoco", &makeMujocoEngine);

}  // namespace

}  // namespace graspsim
