// Private: narrow-phase answers for one pair of elements, with FCL's conventions turned into ours
// (normals from a to b, signed distance as minus the deepest penetration). Included only by
// core/collision/*.cc.
#pragma once

#include <limits>
#include <vector>

#include "core/collision/collision_world.h"
#include "core/collision/collision_world_impl.h"

namespace graspsim::collision_detail {

bool pairCollides(const Element& a, const Element& b);

// Appends up to max_contacts contacts between a and b.
void pairContacts(const Element& a, const Element& b, int max_contacts, std::vector<CollisionContact>& out);

struct PairDistance {
  double distance = 0;  // signed, see DistanceResult
  Vec3 p_WA = Vec3::Zero(), p_WB = Vec3::Zero();
};
// The signed distance of a and b, or +inf when they are at least `bound` [m] apart: FCL's tree
// traversal then prunes every part of a mesh farther than the bound, so showing a pair far is
// cheap. A pair nearer than the bound gets exactly the unbounded answer (the nearest leaf is
// never pruned).
PairDistance pairDistance(const Element& a, const Element& b,
                          double bound = std::numeric_limits<double>::infinity());

}  // namespace graspsim::collision_detail
