// CollisionWorld's queries: a broad-phase sweep finds candidate pairs between two sets, then FCL's
// narrow phase answers for each pair (collision_pairs.cc).
#include <algorithm>
#include <set>

#include "core/collision/collision_pairs.h"
#include "core/collision/collision_world.h"
#include "core/collision/collision_world_impl.h"

namespace graspsim {

using collision_detail::Element;
using collision_detail::SetMask;

namespace {

const Element& elementOf(const fcl::CollisionObjectd* o) { return *static_cast<const Element*>(o->getUserData()); }

// The two sets of a query, and which side is swept through the tree. Each element of the smaller
// side is queried against the whole broad phase; partners outside the other side are skipped.
struct Sweep {
  const CollisionWorld::Impl& world;
  SetMask a, b;
  std::vector<const Element*> query;
  bool query_is_a = true;

  Sweep(const CollisionWorld::Impl& w, const BodySet& set_a, const BodySet& set_b)
      : world(w), a(w.mask(set_a)), b(w.mask(set_b)) {
    auto ea = w.elements(a), eb = w.elements(b);
    query_is_a = ea.size() <= eb.size();
    query = query_is_a ? std::move(ea) : std::move(eb);
  }
  const SetMask& querySide() const { return query_is_a ? a : b; }
  const SetMask& otherSide() const { return query_is_a ? b : a; }

  // Whether (q, o) is a pair this query must look at, counted once even when the sets overlap.
  bool admissible(const Element& q, const Element& o) const {
    if (&q == &o || !otherSide().has(o)) return false;
    // The pair also appears with o as the query; keep only the sweep from the lower order.
    if (querySide().has(o) && otherSide().has(q) && o.order < q.order) return false;
    return q.id.isExtra() || o.id.isExtra() || !world.pairFiltered(q.id.body, o.id.body);
  }
};

// Broad-phase overlap sweep: visit(a_element, b_element) for each admissible pair whose AABBs
// overlap; visit returns true to stop.
template <class Visit>
struct OverlapScan {
  const Sweep* sweep;
  const Element* query;
  Visit* visit;
  bool stop = false;

  static bool callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
    auto& s = *static_cast<OverlapScan*>(data);
    const Element& other = elementOf(o1 == s.query->object.get() ? o2 : o1);
    if (!s.sweep->admissible(*s.query, other)) return false;
    s.stop = s.sweep->query_is_a ? (*s.visit)(*s.query, other) : (*s.visit)(other, *s.query);
    return s.stop;
  }
};

template <class Visit>
void sweepOverlaps(const Sweep& sweep, Visit visit) {
  OverlapScan<Visit> scan{&sweep, nullptr, &visit};
  for (const Element* q : sweep.query) {
    scan.query = q;
    sweep.world.manager.collide(q->object.get(), &scan, &OverlapScan<Visit>::callback);
    if (scan.stop) return;
  }
}

// Broad-phase nearest-pair search. FCL prunes tree nodes farther than the `dist` we hand back.
struct NearestScan {
  const Sweep* sweep;
  const Element* query = nullptr;
  double max_distance;
  DistanceResult best;

  double bound() const { return std::min(best.distance, max_distance); }

  static bool callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data, double& dist) {
    auto& s = *static_cast<NearestScan*>(data);
    const Element& other = elementOf(o1 == s.query->object.get() ? o2 : o1);
    if (s.sweep->admissible(*s.query, other) &&
        s.query->object->getAABB().distance(other.object->getAABB()) <= s.bound()) {
      const bool qa = s.sweep->query_is_a;
      const Element& ea = qa ? *s.query : other;
      const Element& eb = qa ? other : *s.query;
      const collision_detail::PairDistance d = collision_detail::pairDistance(ea, eb, s.bound());
      if (d.distance < s.best.distance && d.distance <= s.max_distance) {
        s.best.distance = d.distance;
        s.best.a = ea.id;
        s.best.b = eb.id;
        s.best.p_WA = d.p_WA;
        s.best.p_WB = d.p_WB;
      }
    }
    // Keep the pruning bound a hair above zero: overlapping boxes are at AABB distance 0, and they
    // may still hold a deeper penetration than the best found so far.
    dist = std::max(s.bound(), 1e-12);
    return false;
  }
};

}  // namespace

bool CollisionWorld::inCollision(const BodySet& a, const BodySet& b) const {
  bool hit = false;
  sweepOverlaps(Sweep(*impl_, a, b), [&](const Element& ea, const Element& eb) {
    hit = collision_detail::pairCollides(ea, eb);
    return hit;
  });
  return hit;
}

std::vector<CollisionContact> CollisionWorld::contacts(const BodySet& a, const BodySet& b, int max_per_pair) const {
  GRASPSIM_CHECK(max_per_pair >= 1, "max_per_pair must be >= 1");
  std::vector<CollisionContact> out;
  sweepOverlaps(Sweep(*impl_, a, b), [&](const Element& ea, const Element& eb) {
    collision_detail::pairContacts(ea, eb, max_per_pair, out);
    return false;
  });
  return out;
}

DistanceResult CollisionWorld::distance(const BodySet& a, const BodySet& b, double max_distance) const {
  const Sweep sweep(*impl_, a, b);
  NearestScan scan{&sweep, nullptr, max_distance, {}};
  for (const Element* q : sweep.query) {
    scan.query = q;
    impl_->manager.distance(q->object.get(), &scan, &NearestScan::callback);
  }
  return scan.best;
}

std::vector<std::pair<int, int>> CollisionWorld::collidingPairs(const BodySet& set) const {
  BodySet bodies_only = set;
  bodies_only.extras.clear();
  std::set<std::pair<int, int>> found;
  sweepOverlaps(Sweep(*impl_, bodies_only, bodies_only), [&](const Element& ea, const Element& eb) {
    const auto key = std::minmax(ea.id.body, eb.id.body);
    if (!found.count(key) && collision_detail::pairCollides(ea, eb)) found.insert(key);
    return false;
  });
  return {found.begin(), found.end()};
}

}  // namespace graspsim
