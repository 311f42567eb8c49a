#include "core/physics/ode/ode_contacts.h"

#include <algorithm>
#include <cstdint>

#include "core/physics/contact_spring.h"

namespace graspsim {

namespace {

Vec3 toVec3(const dReal* v) { return Vec3(v[0], v[1], v[2]); }

int tagOf(dGeomID g) { return static_cast<int>(reinterpret_cast<std::intptr_t>(dGeomGetData(g))); }

// Velocity of the point p_W moving with the body over the coming step.
Vec3 pointVelocity(const ContactBody& body, const Vec3& p_W) { return body.v_WC + body.w_W.cross(p_W - body.p_WC); }

// ODE's mesh colliders stop at the requested count and keep the first points found, which can
// all lie on one side of a support polygon (objects rock). So each pair asks for this many and
// keeps a well-spread subset of max_contacts_per_pair (selectSpreadContacts).
constexpr int kCandidateContacts = 64;

// Points of a pair closer than this in the contact plane, with normals within ~8 degrees, are one
// point (the deepest is kept): mesh colliders report a corner once per triangle touching it,
// some copies at zero depth where a side face crosses the other surface, and redundant rows
// only make the solve jitter.
constexpr double kMergeDistance = 1e-3;  // [m]
constexpr double kSameNormal = 0.99;

// Points closer than this along a direction count as equally far out [m].
constexpr double kSamePoint = 1e-6;
// Points shallower than this fraction of the deepest do not span the support polygon.
constexpr double kShallowFraction = 0.25;

// CFM of a contact resolving a bouncing impact: rigid, like the joints.
constexpr double kImpactCfm = 1e-10;

// Below this tangential speed the slip direction is noise; ODE's default friction axes are used.
constexpr double kSlipDirectionSpeed = 1e-9;  // [m/s]

}  // namespace

OdeContacts::OdeContacts(const SceneModel& model, const PhysicsConfig& config)
    : contact_(config.contact), dt_(config.dt), nmaterial_(static_cast<int>(model.materials.size())) {
  pair_.resize(static_cast<size_t>(nmaterial_) * nmaterial_);
  for (int i = 0; i < nmaterial_; ++i)
    for (int j = 0; j < nmaterial_; ++j) pair_[i * nmaterial_ + j] = model.contact(i, j);
  buffer_.resize(std::max(kCandidateContacts, contact_.max_contacts_per_pair));
  candidates_.reserve(buffer_.size());
  selected_.reserve(buffer_.size());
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
  selectSpreadContacts(n);
  for (int i : selected_) {
    Record r{};
    r.contact.geom = buffer_[i];
    // dCollide reports g1 = o1; ODE's normal points from o2 into o1, i.e. from a to b.
    r.body_b = b1;
    r.geom_b = (*tags_)[tagOf(r.contact.geom.g1)].geom;
    r.body_a = b2;
    r.geom_a = (*tags_)[tagOf(r.contact.geom.g2)].geom;
    const ContactProperties& p = pair_[(*tags_)[tagOf(o1)].material * nmaterial_ + (*tags_)[tagOf(o2)].material];
    setSurface(r, p, bodies[b2], bodies[b1]);
    records_.push_back(r);
  }
}

void OdeContacts::mergeCoincidentContacts(int n) {
  candidates_.clear();
  for (int i = 0; i < n; ++i) {
    const Vec3 p = toVec3(buffer_[i].pos), normal = toVec3(buffer_[i].normal);
    bool merged = false;
    for (int& j : candidates_) {
      const Vec3 d = p - toVec3(buffer_[j].pos);
      if ((d - d.dot(normal) * normal).norm() < kMergeDistance && normal.dot(toVec3(buffer_[j].normal)) > kSameNormal) {
        if (buffer_[i].depth > buffer_[j].depth) j = i;
        merged = true;
        break;
      }
    }
    if (!merged) candidates_.push_back(i);
  }
}

void OdeContacts::selectSpreadContacts(int n) {
  mergeCoincidentContacts(n);
  selected_.clear();
  const int m = static_cast<int>(candidates_.size());
  if (m <= contact_.max_contacts_per_pair) {
    selected_ = candidates_;
    return;
  }
  const int keep = contact_.max_contacts_per_pair;
  auto chosen = [&](int i) { return std::find(selected_.begin(), selected_.end(), i) != selected_.end(); };
  // The extreme points along fixed directions of the contact plane (from the first normal),
  // deepest point first: a choice that stays the same while the candidate points do.
  dVector3 n_ode = {buffer_[0].normal[0], buffer_[0].normal[1], buffer_[0].normal[2], 0}, t1_ode, t2_ode;
  dPlaneSpace(n_ode, t1_ode, t2_ode);
  const Vec3 t1 = toVec3(t1_ode), t2 = toVec3(t2_ode);
  int deepest = candidates_[0];
  for (int i : candidates_)
    if (buffer_[i].depth > buffer_[deepest].depth) deepest = i;
  selected_.push_back(deepest);
  // Only points at least kShallowFraction as deep as the deepest compete: a support polygon
  // spanned by barely touching points carries little. Ties within kSamePoint go to depth.
  const double min_depth = kShallowFraction * buffer_[deepest].depth;
  static const double kDirections[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
  for (const auto& d : kDirections) {
    if (static_cast<int>(selected_.size()) >= keep) break;
    const Vec3 dir = d[0] * t1 + d[1] * t2;
    double far = -dInfinity;
    for (int i : candidates_)
      if (buffer_[i].depth >= min_depth) far = std::max(far, toVec3(buffer_[i].pos).dot(dir));
    int best = -1;
    for (int i : candidates_)
      if (buffer_[i].depth >= min_depth && toVec3(buffer_[i].pos).dot(dir) >= far - kSamePoint &&
          (best < 0 || buffer_[i].depth > buffer_[best].depth))
        best = i;
    if (!chosen(best)) selected_.push_back(best);
  }
  // A budget beyond the nine extremes takes the deepest of the rest.
  while (static_cast<int>(selected_.size()) < keep) {
    int next = -1;
    for (int i : candidates_)
      if (!chosen(i) && (next < 0 || buffer_[i].depth > buffer_[next].depth)) next = i;
    selected_.push_back(next);
  }
}

void OdeContacts::setSurface(Record& r, const ContactProperties& p, const ContactBody& a, const ContactBody& b) const {
  dSurfaceParameters& s = r.contact.surface;
  const Vec3 p_W = toVec3(r.contact.geom.pos);
  const Vec3 n_W = toVec3(r.contact.geom.normal);
  const Vec3 v_rel = pointVelocity(b, p_W) - pointVelocity(a, p_W);  // of b relative to a
  // Friction pyramid scaled by the normal force (Approx1), both axes with mu.
  s.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  s.mu = p.friction;
  // The spring-damper as ODE's per-contact ERP/CFM (core/physics/contact_spring.h); b is rigid.
  const SoftConstraint soft = softConstraint(contactSpring(contact_, a.rigid ? a.mass : 0.0, b.mass), dt_);
  s.soft_erp = soft.erp;
  s.soft_cfm = soft.cfm;
  // An impact above the threshold bounces as a rigid contact: ODE's bounce sets the separating
  // speed to restitution x approach speed, which a soft (CFM) row would only partly reach, and
  // a damped spring alone loses the energy the restitution says to keep.
  const double approach = -v_rel.dot(n_W);
  if (p.restitution > 0 && approach > contact_.restitution_threshold) {
    s.mode |= dContactBounce;
    s.bounce = p.restitution;
    s.bounce_vel = contact_.restitution_threshold;
    s.soft_cfm = kImpactCfm;
  }
  // A pyramid resists up to sqrt(2) mu N along its diagonals; aligning its first axis with the
  // direction the contact is about to slip makes it resist exactly mu N where it matters (onset
  // of sliding and sliding), as a friction cone would.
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
