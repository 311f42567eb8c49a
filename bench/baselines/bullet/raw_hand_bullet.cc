// Raw Bullet baseline of an articulated scene (see bench/baselines/raw_hand.h): stock Bullet bodies,
// compound shapes, btHingeConstraints with limits and per-pair contact parameters set through
// Bullet's own contact-added callback, stepped by btDiscreteDynamicsWorld.
#include <algorithm>
#include <memory>
#include <vector>

#include "bench/baselines/bullet/raw_bullet_world.h"
#include "bench/baselines/raw_hand.h"
#include "core/common/error.h"
#include "core/physics/articulation.h"
#include "core/physics/bullet/bullet_convert.h"  // header-only Eigen <-> Bullet conversions, exact in double
#include "core/physics/physics_engine.h"
#include "core/physics/principal_frame.h"

namespace graspsim {
namespace {

using bullet_detail::toBt;
using bullet_detail::toEigen;

// A compound whose contact generation distance is the configured margin (graspsim's backend does
// the same; Bullet would derive one from the shape's size).
class MarginCompound : public btCompoundShape {
 public:
  explicit MarginCompound(double margin) : btCompoundShape(true), margin_(margin) {}
  btScalar getContactBreakingThreshold(btScalar) const override { return margin_; }

 private:
  double margin_;
};

// Every collision object's user pointer is its scene's contact table, its user index its body;
// child shapes carry their geometry index. Bullet calls this for each point a collision adds or
// refreshes (objects flagged CF_CUSTOM_MATERIAL_CALLBACK), before the solver sees it.
bool contactAdded(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int, const btCollisionObjectWrapper* w1, int, int) {
  const auto* table = static_cast<const RawContactTable*>(w0->getCollisionObject()->getUserPointer());
  const RawPairContact& p = table->at(w0->getCollisionObject()->getUserIndex(), w0->getCollisionShape()->getUserIndex(),
                                      w1->getCollisionObject()->getUserIndex(), w1->getCollisionShape()->getUserIndex());
  cp.m_combinedFriction = p.friction;
  cp.m_combinedRestitution = p.restitution;
  cp.m_contactPointFlags |= BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
  cp.m_combinedContactStiffness1 = p.spring.stiffness;
  cp.m_combinedContactDamping1 = p.spring.damping;
  return true;
}

std::unique_ptr<btCollisionShape> primitive(const Body& body, const Geometry& g, double margin) {
  // Box and cylinder margins lie inside the shape (rounded edges); at most a quarter of the
  // smallest half-size, as in graspsim's backend.
  auto inside = [&](btConvexInternalShape* s, double half) { s->setMargin(std::min(margin, 0.25 * half)); };
  if (const auto* box = std::get_if<BoxShape>(&g.shape)) {
    auto s = std::make_unique<btBoxShape>(toBt(Vec3(0.5 * box->size)));
    inside(s.get(), 0.5 * box->size.minCoeff());
    return s;
  }
  if (const auto* cyl = std::get_if<CylinderShape>(&g.shape)) {
    auto s = std::make_unique<btCylinderShapeZ>(btVector3(cyl->radius, cyl->radius, 0.5 * cyl->length));
    inside(s.get(), std::min(cyl->radius, 0.5 * cyl->length));
    return s;
  }
  if (const auto* cap = std::get_if<CapsuleShape>(&g.shape)) return std::make_unique<btCapsuleShapeZ>(cap->radius, cap->length);
  if (const auto* sphere = std::get_if<SphereShape>(&g.shape)) return std::make_unique<btSphereShape>(sphere->radius);
  throw InputError(g.loc, "body '" + body.name + "' geometry '" + g.name + "': the raw Bullet baseline supports primitives only");
}

// Rotation whose z column is the unit axis (a hinge turns about its frames' z).
Mat3 hingeFrame(const Vec3& axis) {
  return Quat::FromTwoVectors(Vec3::UnitZ(), axis.normalized()).toRotationMatrix();
}

class RawBulletScene : public RawArticulatedScene {
 public:
  RawBulletScene(const SceneModel& model, const PhysicsConfig& config, const SimState& initial)
      : model_(model), config_(config), table_(model, config), world_(toBt(model.gravity), config.solver_iterations) {
    gContactAddedCallback = &contactAdded;  // one function for every raw scene; the data is per object
    const std::vector<BodyState> states = bodyStatesFromState(model, initial);
    for (size_t b = 0; b < model.bodies.size(); ++b) addBody(static_cast<int>(b), states[b]);
    const Articulation art = describeArticulation(model);
    if (!art.welds.empty()) throw InputError(model.bodies[art.welds[0].child_body].loc, "the raw Bullet baseline has no welds");
    for (const JointAttachment& a : art.joints) addHinge(a);
  }

  void step(const VecX& tau) override {
    for (const Hinge& h : hinges_) {
      // The joint's effort as equal and opposite torques about its axis (as Simulator does).
      const btVector3 axis = h.c->getRigidBodyA().getWorldTransform().getBasis() * h.c->getAFrame().getBasis().getColumn(2);
      h.child->applyTorque(tau[h.joint] * axis);
      if (h.parent->getInvMass() > 0) h.parent->applyTorque(-tau[h.joint] * axis);
    }
    world_.step(config_.dt);  // clears the forces after the step
  }

  void jointStates(VecX& q, VecX& qd) const override {
    for (const Hinge& h : hinges_) {
      const btVector3 axis = h.parent->getWorldTransform().getBasis() * h.c->getAFrame().getBasis().getColumn(2);
      q[h.joint] = h.c->getHingeAngle();
      qd[h.joint] = axis.dot(h.child->getAngularVelocity() - h.parent->getAngularVelocity());
    }
  }

  int contacts(int body_a, int body_b) const override {
    return world_.contacts(body_a < 0 ? nullptr : bodies_[body_a], body_b < 0 ? nullptr : bodies_[body_b]);
  }
  Vec3 comPosition(int body) const override { return toEigen(bodies_[body]->getCenterOfMassPosition()); }

 private:
  struct Hinge {
    int joint;
    btRigidBody *parent, *child;
    btHingeConstraint* c;
  };

  void addBody(int b, const BodyState& s) {
    const Body& body = model_.bodies[b];
    const bool rigid = body.kind == BodyKind::Rigid;
    const PrincipalFrame pf = rigid ? principalFrame(body.mass) : PrincipalFrame{};  // C = B unless rigid
    X_CB_.push_back(pf.X_BC.inverse());
    auto compound = std::make_unique<MarginCompound>(config_.contact.margin);
    for (size_t g = 0; g < body.geometries.size(); ++g) {
      shapes_.push_back(primitive(body, body.geometries[g], config_.contact.margin));
      shapes_.back()->setUserIndex(static_cast<int>(g));
      compound->addChildShape(toBt(X_CB_.back() * body.geometries[g].X_BG), shapes_.back().get());
    }
    btCollisionShape* shape = compound.get();
    shapes_.push_back(std::move(compound));
    btRigidBody* rb = world_.addBody(shape, rigid ? body.mass.mass : 0.0, toBt(pf.moments), toBt(s.X_WB * pf.X_BC),
                                     body.kind == BodyKind::Kinematic);
    rb->setUserIndex(b);
    rb->setUserPointer(const_cast<RawContactTable*>(&table_));
    rb->setCollisionFlags(rb->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
    bodies_.push_back(rb);
  }

  void addHinge(const JointAttachment& a) {
    const Joint& joint = model_.joints[a.joint];
    if (joint.type != JointType::Revolute || a.parent_body < 0)
      throw InputError(joint.loc, "joint '" + joint.name + "': the raw Bullet baseline has revolute joints between bodies only");
    const Pose R = makePose(Vec3::Zero(), hingeFrame(a.axis_J));
    btRigidBody* parent = bodies_[a.parent_body];
    btRigidBody* child = bodies_[a.child_body];
    auto hinge = std::make_unique<btHingeConstraint>(*parent, *child, toBt(X_CB_[a.parent_body] * a.X_PJ * R),
                                                     toBt(X_CB_[a.child_body] * R), /*useReferenceFrameA=*/true);
    if (joint.limits.upper - joint.limits.lower < 2 * kPi - 1e-9) hinge->setLimit(joint.limits.lower, joint.limits.upper);
    hinges_.push_back({a.joint, parent, child, hinge.get()});
    world_.addConstraint(std::move(hinge));
  }

  const SceneModel& model_;
  PhysicsConfig config_;
  RawContactTable table_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;  // before the world: destroyed after it
  raw_bullet::RawBulletWorld world_;
  std::vector<btRigidBody*> bodies_;  // (nbody)
  std::vector<Pose> X_CB_;            // (nbody) body frame in the simulated (COM) frame
  std::vector<Hinge> hinges_;
};

}  // namespace

std::unique_ptr<RawArticulatedScene> makeRawBulletScene(const SceneModel& model, const PhysicsConfig& config,
                                                        const SimState& initial) {
  return std::make_unique<RawBulletScene>(model, config, initial);
}

}  // namespace graspsim
