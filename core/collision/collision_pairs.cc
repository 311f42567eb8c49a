#include "core/collision/collision_pairs.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace graspsim::collision_detail {

namespace {

// Solver settings; see the tests for the accuracy they buy.
constexpr fcl::GJKSolverType kCollisionSolver = fcl::GST_LIBCCD;  // its EPA gives usable depths
constexpr fcl::GJKSolverType kDistanceSolver = fcl::GST_LIBCCD;
constexpr double kGjkTolerance = 1e-6;
constexpr double kDistanceTolerance = 1e-8;
// Contacts examined to find the deepest penetration of a penetrating pair (meshes give one per
// triangle pair).
constexpr int kDepthContacts = 32;

// FCL evaluates a (shape, mesh) pair as (mesh, shape) and then reports normals and nearest points
// in that order. We order each pair ourselves so the direction of what comes back is known.
struct Ordered {
  const Element* first;
  const Element* second;
  bool swapped;
};
Ordered order(const Element& a, const Element& b) {
  const bool swap = a.geometry->getObjectType() == fcl::OT_GEOM && b.geometry->getObjectType() == fcl::OT_BVH;
  return swap ? Ordered{&b, &a, true} : Ordered{&a, &b, false};
}

fcl::CollisionRequestd collisionRequest(int max_contacts, bool enable_contact) {
  fcl::CollisionRequestd request(static_cast<size_t>(max_contacts), enable_contact);
  request.gjk_solver_type = kCollisionSolver;
  request.gjk_tolerance = kGjkTolerance;
  return request;
}

size_t collide(const Ordered& p, const fcl::CollisionRequestd& request, fcl::CollisionResultd& result) {
  return fcl::collide(p.first->object.get(), p.second->object.get(), request, result);
}

}  // namespace

bool pairCollides(const Element& a, const Element& b) {
  fcl::CollisionResultd result;
  collide(order(a, b), collisionRequest(1, false), result);
  return result.isCollision();
}

void pairContacts(const Element& a, const Element& b, int max_contacts, std::vector<CollisionContact>& out) {
  const Ordered p = order(a, b);
  fcl::CollisionResultd result;
  collide(p, collisionRequest(max_contacts, true), result);
  for (size_t i = 0; i < result.numContacts(); ++i) {
    const fcl::Contactd& c = result.getContact(i);
    CollisionContact contact;
    contact.a = a.id;
    contact.b = b.id;
    contact.p_W = c.pos;
    contact.n_W = p.swapped ? Vec3(-c.normal) : Vec3(c.normal);  // FCL: from its first to its second
    // FCL 0.7's sphere-triangle test reports the depth negated; every other pair reports it >= 0.
    contact.depth = std::abs(c.penetration_depth);
    out.push_back(contact);
  }
}

PairDistance pairDistance(const Element& a, const Element& b, double bound) {
  const Ordered p = order(a, b);
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  // FCL's negative distances depend on solver and shape type (often just -1); we compute our own
  // from the collision query below, the same way for every shape type.
  request.enable_signed_distance = false;
  request.gjk_solver_type = kDistanceSolver;
  request.distance_tolerance = kDistanceTolerance;
  // FCL updates its result only with strictly nearer leaves and keeps what the result starts
  // with: starting at the bound (a hair above, so a pair at exactly the bound still counts) makes
  // its traversal skip whatever is farther. FCL stops at once on a start <= 0, hence bound > 0.
  const bool bounded = bound > 0 && std::isfinite(bound);
  fcl::DistanceResultd result(bounded ? std::nextafter(bound, std::numeric_limits<double>::infinity())
                                      : std::numeric_limits<double>::max());
  const fcl::CollisionGeometryd* g1 = p.first->geometry.get();
  const fcl::CollisionGeometryd* g2 = p.second->geometry.get();
  if (g1->getObjectType() == fcl::OT_BVH && p.second->sphere_as_capsule) g2 = p.second->sphere_as_capsule.get();
  fcl::distance(g1, p.first->object->getTransform(), g2, p.second->object->getTransform(), request, result);
  PairDistance d;
  if (bounded && result.o1 == nullptr) {  // no leaf nearer than the bound
    d.distance = std::numeric_limits<double>::infinity();
    return d;
  }
  d.distance = result.min_distance;
  d.p_WA = result.nearest_points[0];
  d.p_WB = result.nearest_points[1];
  if (p.swapped) std::swap(d.p_WA, d.p_WB);
  if (d.distance > 0) return d;

  // Touching or penetrating: minus the deepest contact's depth, at that contact's point.
  fcl::CollisionResultd contacts;
  collide(p, collisionRequest(kDepthContacts, true), contacts);
  if (!contacts.isCollision()) {
    d.distance = 0;
    return d;
  }
  const fcl::Contactd* deepest = &contacts.getContact(0);
  for (size_t i = 1; i < contacts.numContacts(); ++i)
    if (std::abs(contacts.getContact(i).penetration_depth) > std::abs(deepest->penetration_depth))
      deepest = &contacts.getContact(i);
  d.distance = -std::abs(deepest->penetration_depth);  // abs: see pairContacts
  d.p_WA = d.p_WB = deepest->pos;
  return d;
}

}  // namespace graspsim::collision_detail
