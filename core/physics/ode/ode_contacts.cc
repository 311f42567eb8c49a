#include "core/physics/ode/ode_contacts.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace graspsim {

namespace {

Vec3 toVec3(const dReal* v) { return Vec3(v[0], v[1], v[2]); }

int tagOf(dGeomID g) { return static_cast<int>(reinterpret_cast<std::intptr_t>(dGeomGetData(g))); }

// Velocity of the point p_W moving with the body over the coming step.
Vec3 pointVelocity(const ContactBody& body, const Vec3& p_W) { return body.v_WC + body.w_W.cross(p_W - body.p_WC); }

// Below this tangential speed the slip direction is noise; ODE's default friction axes are used.
constexpr double kSlipDirectionSpeed = 1e-9;  // [m/s]

}  // namespace

SoftContact softContact(const ContactModelConfig& contact, double m_eff, double dt) {
  const double k = contact.stiffness;
  const double c = 2.0 * contact.damping_ratio * std::sqrt(k * m_eff);
  return {dt * k / (dt * k + c), 1.0 / (dt * k + c)};
}

OdeContacts::OdeContacts(const SceneModel& model, const PhysicsConfig& config)
    : contact_(config.contact), dt_(config.dt), nmaterial_(static_cast<int>(model.materials.size())) {
  pair_.resize(static_cast<size_t>(nmaterial_) * nmaterial_);
  for (int i = 0; i < nmaterial_; ++i)
    for (int j = 0; j < nmaterial_; ++j) pair_[i * nmaterial_ + j] = model.contact(i, j);
  buffer_.resize(contact_.max_contacts_per_pair);
}

void OdeContacts::generate(dWorldID world, dSpaceID space, dJointGroupID group, const std::vector<ContactBody>& bodies,
                           const std::vector<GeomTag>& tags) {
  records_.clear();
  bodies_ = &bodies;
  tags_ = &tags;
  dSpaceCollide(space, this, &OdeContacts::nearCallback);
  bodies_ = nullptr;
  tags_ = nullptr;
  // Joints are created only now, when the feedback array has its final size: ODE keeps a pointer
  // into it until the step has written the forces.
  feedback_.resize(records_.size());
  for (size_t i = 0; i < records_.size(); ++i) {
    const Record& r = records_[i];
    const dJointID j = dJointCreateContact(world, group, &r.contact);
    dJointAttach(j, dGeomGetBody(r.contact.geom.g1), dGeomGetBody(r.contact.geom.g2));
    dJointSetFeedback(j, &feedback_[i]);
  }
}

void OdeContacts::nearCallback(void* self, dGeomID o1, dGeomID o2) { static_cast<OdeContacts*>(self)->collidePair(o1, o2); }

void OdeContacts::collidePair(dGeomID o1, dGeomID o2) {
  const std::vector<ContactBody>& bodies = *bodies_;
  int b1 = (*tags_)[tagOf(o1)].body, b2 = (*tags_)[tagOf(o2)].body;
  if (bodies[b1].parent == b2 || bodies[b2].parent == b1) return;  // jointed or welded neighbours
  // Category bits already dropped pairs of two non-rigid bodies; put the rigid one first so the
  // contact joint's body 1 always exists and its feedback f1 is the force on it.
  if (!bodies[b1].rigid) {
    std::swap(o1, o2);
    std::swap(b1, b2);
  }
  const int n = dCollide(o1, o2, static_cast<int>(buffer_.size()), buffer_.data(), sizeof(dContactGeom));
  for (int i = 0; i < n; ++i) {
    Record r{};
    r.contact.geom = buffer_[i];
    // dCollide reports g1 = o1; ODE's normal points from o2 into o1, i.e. from a to b.
    r.body_b = b1;
    r.geom_b = (*tags_)[tagOf(r.contact.geom.g1)].geom;
    r.body_a = b2;
    r.geom_a = (*tags_)[tagOf(r.contact.geom.g2)].geom;
    const ContactProperties& p = pair_[(*tags_)[tagOf(o1)].material * nmaterial_ + (*tags_)[tagOf(o2)].material];
    r.contact.surface.mu = p.friction;
    if (p.restitution > 0) {
      r.contact.surface.mode |= dContactBounce;
      r.contact.surface.bounce = p.restitution;
      r.contact.surface.bounce_vel = contact_.restitution_threshold;
    }
    setSurface(r, bodies[b2], bodies[b1]);
    records_.push_back(r);
  }
}

void OdeContacts::setSurface(Record& r, const ContactBody& a, const ContactBody& b) const {
  dSurfaceParameters& s = r.contact.surface;
  // Friction pyramid scaled by the normal force (Approx1), both axes with mu.
  s.mode |= dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  const double m_eff = a.rigid ? std::min(a.mass, b.mass) : b.mass;
  const SoftContact soft = softContact(contact_, m_eff, dt_);
  s.soft_erp = soft.erp;
  s.soft_cfm = soft.cfm;
  // A pyramid resists up to sqrt(2) mu N along its diagonals; aligning its first axis with the
  // direction the contact is about to slip makes it resist exactly mu N where it matters (onset
  // of sliding and sliding), as a friction cone would.
  const Vec3 p_W = toVec3(r.contact.geom.pos);
  const Vec3 n_W = toVec3(r.contact.geom.normal);
  const Vec3 v_rel = pointVelocity(b, p_W) - pointVelocity(a, p_W);
  const Vec3 v_t = v_rel - v_rel.dot(n_W) * n_W;
  const double speed = v_t.norm();
  if (speed > kSlipDirectionSpeed) {
    const Vec3 t = v_t / speed;
    s.mode |= dContactFDir1;
    for (int k = 0; k < 3; ++k) r.contact.fdir1[k] = t[k];
  }
}

void OdeContacts::read(ContactList& out) const {
  out.reserve(out.size() + records_.size());
  for (size_t i = 0; i < records_.size(); ++i) {
    const Record& r = records_[i];
    Contact c;
    c.body_a = r.body_a;
    c.geom_a = r.geom_a;
    c.body_b = r.body_b;
    c.geom_b = r.geom_b;
    c.p_W = toVec3(r.contact.geom.pos);
    c.n_W = toVec3(r.contact.geom.normal);
    c.depth = std::max(0.0, static_cast<double>(r.contact.geom.depth));
    const Vec3 f_b = toVec3(feedback_[i].f1);  // force on ODE body 1 = b
    c.normal_force = std::max(0.0, f_b.dot(c.n_W));
    c.friction_W = f_b - f_b.dot(c.n_W) * c.n_W;
    out.push_back(c);
  }
}

}  // namespace graspsim
