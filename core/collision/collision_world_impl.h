// Private: CollisionWorld's state, shared by collision_world.cc (building, moving) and
// collision_queries.cc (the queries). Included only by core/collision/*.cc.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/collision/collision_world.h"
#include "core/collision/fcl_include.h"
#include "core/collision/fcl_shapes.h"

namespace graspsim {

namespace collision_detail {

// One FCL object and what it stands for. The FCL object's user data points back here.
struct Element {
  ElementId id;
  int order = 0;                 // unique and stable: scene elements in (body, geometry) order, then extras by id
  int frame = -1;                // scene geometry: the body's frame
  Pose X_BG = Pose::Identity();  // scene geometry: pose in the body frame
  std::string name;
  FclGeometryPtr geometry;
  // Spheres only: the same sphere as a capsule of zero length, for distances to meshes. FCL 0.7's
  // closed-form sphere-triangle distance returns nearest points in local frames and leaves the
  // distance unset when they intersect; the generic GJK path has neither problem.
  FclGeometryPtr sphere_as_capsule;
  std::unique_ptr<fcl::CollisionObjectd> object;
};

// Membership of a BodySet for the tests inside broad-phase callbacks: a flag per body, and the
// (few) live extra ids sorted. Extra ids grow without reuse, so they get no dense table.
struct SetMask {
  std::vector<uint8_t> body;
  std::vector<int> extra;
  bool has(const Element& e) const {
    if (e.id.isExtra()) return std::binary_search(extra.begin(), extra.end(), e.id.extra);
    return body[e.id.body] != 0;
  }
};

}  // namespace collision_detail

struct CollisionWorld::Impl {
  SceneModelPtr model;
  std::vector<std::unique_ptr<collision_detail::Element>> scene;          // every body geometry
  std::vector<std::vector<collision_detail::Element*>> body_elements;     // per body
  std::map<int, std::unique_ptr<collision_detail::Element>> extras;       // by id
  int next_extra_id = 0;
  std::vector<uint8_t> filtered;  // (nbody x nbody) pair filter, symmetric
  collision_detail::FclGeometryCache cache;
  fcl::DynamicAABBTreeCollisionManagerd manager;  // over every live element

  int numBodies() const { return static_cast<int>(model->bodies.size()); }
  bool pairFiltered(int a, int b) const { return filtered[a * numBodies() + b] != 0; }
  void filterPair(int a, int b) {
    filtered[a * numBodies() + b] = 1;
    filtered[b * numBodies() + a] = 1;
  }
  collision_detail::SetMask mask(const BodySet& set) const;
  // The live elements of a set, each once, in order.
  std::vector<const collision_detail::Element*> elements(const collision_detail::SetMask& set) const;
  // Builds an FCL object for an element whose geometry is set, registers it in the broad phase.
  void attach(collision_detail::Element& e, const Pose& X_WG);
};

}  // namespace graspsim
