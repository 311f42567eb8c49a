// Raw ODE baseline of an articulated scene (see bench/baselines/raw_hand.h): stock ODE bodies,
// primitive geoms, hinge joints with stops, contact joints with the pair's friction and soft
// ERP/CFM, stepped by dWorldQuickStep.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "bench/baselines/ode/raw_ode_world.h"
#include "bench/baselines/raw_hand.h"
#include "core/common/error.h"
#include "core/kinematics/forward.h"
#include "core/physics/articulation.h"
#include "core/physics/physics_engine.h"
#include "core/physics/principal_frame.h"

namespace graspsim {
namespace {

void setPose(dBodyID b, const Pose& X_WC) {
  const Quat q(X_WC.linear());
  dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetPosition(b, X_WC.translation().x(), X_WC.translation().y(), X_WC.translation().z());
  dBodySetQuaternion(b, dq);
}

dGeomID primitive(const Body& body, const Geometry& g) {
  if (const auto* box = std::get_if<BoxShape>(&g.shape)) return dCreateBox(nullptr, box->size.x(), box->size.y(), box->size.z());
  if (const auto* cyl = std::get_if<CylinderShape>(&g.shape)) return dCreateCylinder(nullptr, cyl->radius, cyl->length);
  if (const auto* cap = std::get_if<CapsuleShape>(&g.shape)) return dCreateCapsule(nullptr, cap->radius, cap->length);
  if (const auto* sphere = std::get_if<SphereShape>(&g.shape)) return dCreateSphere(nullptr, sphere->radius);
  throw InputError(g.loc, "body '" + body.name + "' geometry '" + g.name + "': the raw ODE baseline supports primitives only");
}

class RawOdeScene : public RawArticulatedScene {
 public:
  RawOdeScene(const SceneModel& model, const PhysicsConfig& config, const SimState& initial)
      : model_(model), config_(config), table_(model, config),
        ode_(model.gravity.x(), model.gravity.y(), model.gravity.z(), config.solver_iterations) {
    // Joints are created in the zero configuration (ODE takes the current relative pose as angle
    // 0), then every body moves to its initial pose.
    SimState zero = makeInitialState(model);
    zero.q.setZero();
    forwardKinematics(model, zero);
    for (size_t b = 0; b < model.bodies.size(); ++b) addBody(static_cast<int>(b), zero.X_WF[model.bodies[b].frame]);
    const Articulation art = describeArticulation(model);
    if (!art.welds.empty()) throw InputError(model.bodies[art.welds[0].child_body].loc, "the raw ODE baseline has no welds");
    for (const JointAttachment& a : art.joints) addHinge(a, zero);
    for (size_t b = 0; b < model.bodies.size(); ++b)
      if (bodies_[b]) setPose(bodies_[b], initial.X_WF[model.bodies[b].frame] * X_BC_[b]);
    counts_.reserve(64);
  }

  void step(const VecX& tau) override {
    // The joint's effort as equal and opposite torques about its axis (as Simulator does).
    for (const Hinge& h : hinges_) dJointAddHingeTorque(h.id, tau[h.joint]);
    counts_.clear();
    ode_.step(config_.dt, &RawOdeScene::nearCallback, this);
  }

  void jointStates(VecX& q, VecX& qd) const override {
    for (const Hinge& h : hinges_) {
      q[h.joint] = dJointGetHingeAngle(h.id);
      qd[h.joint] = dJointGetHingeAngleRate(h.id);
    }
  }

  int contacts(int body_a, int body_b) const override {
    int n = 0;
    for (const PairCount& p : counts_)
      if (((body_a < 0 || p.a == body_a) && (body_b < 0 || p.b == body_b)) || ((body_a < 0 || p.b == body_a) && (body_b < 0 || p.a == body_b)))
        n += p.n;
    return n;
  }
  Vec3 comPosition(int body) const override {
    const dReal* p = dBodyGetPosition(bodies_[body]);
    return Vec3(p[0], p[1], p[2]);
  }

 private:
  struct Tag {
    int body, geom;
  };
  struct Hinge {
    int joint;
    dJointID id;
  };

  void addBody(int b, const Pose& X_WB) {
    const Body& body = model_.bodies[b];
    dBodyID id = nullptr;
    Pose X_BC = Pose::Identity();
    if (body.kind == BodyKind::Rigid) {
      const PrincipalFrame pf = principalFrame(body.mass);
      X_BC = pf.X_BC;
      dMass m;
      dMassSetParameters(&m, body.mass.mass, 0, 0, 0, pf.moments.x(), pf.moments.y(), pf.moments.z(), 0, 0, 0);
      id = dBodyCreate(ode_.world());
      dBodySetMass(id, &m);
    } else if (body.kind == BodyKind::Kinematic) {
      id = dBodyCreate(ode_.world());
      dBodySetKinematic(id);  // zero velocity: stays put, is never pushed
    }
    if (id) setPose(id, X_WB * X_BC);
    bodies_.push_back(id);
    X_BC_.push_back(X_BC);
    for (size_t k = 0; k < body.geometries.size(); ++k) {
      const Geometry& geom = body.geometries[k];
      const dGeomID g = primitive(body, geom);
      dSpaceAdd(ode_.space(), g);
      dGeomSetData(g, reinterpret_cast<void*>(static_cast<std::intptr_t>(tags_.size())));  // index into tags_
      tags_.push_back({b, static_cast<int>(k)});
      const Pose X = id ? Pose(X_BC.inverse() * geom.X_BG) : Pose(X_WB * geom.X_BG);
      const Quat q(X.linear());
      dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
      if (id) {
        dGeomSetBody(g, id);
        dGeomSetOffsetPosition(g, X.translation().x(), X.translation().y(), X.translation().z());
        dGeomSetOffsetQuaternion(g, dq);
      } else {
        dGeomSetPosition(g, X.translation().x(), X.translation().y(), X.translation().z());
        dGeomSetQuaternion(g, dq);
      }
    }
  }

  void addHinge(const JointAttachment& a, const SimState& zero) {
    const Joint& joint = model_.joints[a.joint];
    if (joint.type != JointType::Revolute || a.parent_body < 0)
      throw InputError(joint.loc, "joint '" + joint.name + "': the raw ODE baseline has revolute joints between bodies only");
    const Pose X_WJ = zero.X_WF[model_.bodies[a.parent_body].frame] * a.X_PJ;
    const Vec3 axis = X_WJ.linear() * a.axis_J, p = X_WJ.translation();
    const dJointID j = dJointCreateHinge(ode_.world(), nullptr);
    dJointAttach(j, bodies_[a.child_body], bodies_[a.parent_body]);  // body 1 = child: angle +q
    dJointSetHingeAnchor(j, p.x(), p.y(), p.z());
    dJointSetHingeAxis(j, axis.x(), axis.y(), axis.z());
    if (joint.limits.lower > -kPi) dJointSetHingeParam(j, dParamLoStop, joint.limits.lower);  // stops work in (-pi, pi)
    if (joint.limits.upper < kPi) dJointSetHingeParam(j, dParamHiStop, joint.limits.upper);
    hinges_.push_back({a.joint, j});
  }

  static void nearCallback(void* data, dGeomID g1, dGeomID g2) { static_cast<RawOdeScene*>(data)->collide(g1, g2); }

  void collide(dGeomID g1, dGeomID g2) {
    const dBodyID b1 = dGeomGetBody(g1), b2 = dGeomGetBody(g2);
    const auto dynamic = [](dBodyID b) { return b != nullptr && !dBodyIsKinematic(b); };
    if (!dynamic(b1) && !dynamic(b2)) return;                             // neither moves by force
    if (b1 && b2 && dAreConnectedExcluding(b1, b2, dJointTypeContact)) return;  // jointed neighbours
    const Tag& t1 = tags_[reinterpret_cast<std::intptr_t>(dGeomGetData(g1))];
    const Tag& t2 = tags_[reinterpret_cast<std::intptr_t>(dGeomGetData(g2))];
    const RawPairContact& p = table_.at(t1.body, t1.geom, t2.body, t2.geom);
    const int max = config_.contact.max_contacts_per_pair;
    dContact c[16];
    const int n = dCollide(g1, g2, std::min(max, 16), &c[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
      c[i].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c[i].surface.mu = p.friction;
      c[i].surface.soft_erp = p.soft.erp;
      c[i].surface.soft_cfm = p.soft.cfm;
      if (p.restitution > 0) {
        c[i].surface.mode |= dContactBounce;
        c[i].surface.bounce = p.restitution;
        c[i].surface.bounce_vel = config_.contact.restitution_threshold;
      }
      dJointAttach(dJointCreateContact(ode_.world(), ode_.contactGroup(), &c[i]), b1, b2);
    }
    if (n > 0) counts_.push_back({t1.body, t2.body, n});
  }

  const SceneModel& model_;
  PhysicsConfig config_;
  RawContactTable table_;
  raw_ode::RawOdeWorld ode_;
  std::vector<dBodyID> bodies_;  // (nbody) null for fixed bodies
  std::vector<Pose> X_BC_;       // (nbody) simulated (COM) frame in the body frame
  std::vector<Tag> tags_;
  std::vector<Hinge> hinges_;
  struct PairCount {
    int a, b, n;
  };
  std::vector<PairCount> counts_;  // contact points of the last step per colliding geometry pair
};

}  // namespace

std::unique_ptr<RawArticulatedScene> makeRawOdeScene(const SceneModel& model, const PhysicsConfig& config,
                                                     const SimState& initial) {
  return std::make_unique<RawOdeScene>(model, config, initial);
}

}  // namespace graspsim
