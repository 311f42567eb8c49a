// Private: turning our Shapes into FCL collision geometry. Included only by core/collision/*.cc.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>

#include "core/collision/collision_world.h"
#include "core/collision/fcl_include.h"
#include "core/scene/geometry.h"

namespace graspsim::collision_detail {

using FclGeometryPtr = std::shared_ptr<fcl::CollisionGeometryd>;

// Why a shape cannot become collision geometry; empty when it can. Scene shapes were checked by the
// compiler already; extra geometry comes straight from the planner and is checked here.
std::string findShapeProblem(const Shape& shape);

// Why a mesh cannot be used as ExtraMode::Convex (open, or some vertex in front of some face's
// plane); empty when it can. O(vertices x triangles): meant for the planner's small volumes.
std::string findConvexProblem(const TriMesh& mesh);

// See Element::sphere_as_capsule; null for every other shape.
FclGeometryPtr sphereAsCapsule(const Shape& shape);

// Builds FCL geometry, reusing one hierarchy (or polytope) per TriMesh: a mesh placed many times,
// e.g. the same finger link mesh on several fingers, or in several worlds built from one scene,
// costs one build (remembered process-wide while the mesh lives). Extra geometry passes
// remember = false and gets its own: the cache then cannot grow while a planner adds and removes
// volumes, and adding one never touches geometry that copies on other threads share.
class FclGeometryCache {
 public:
  FclGeometryPtr make(const Shape& shape, ExtraMode mode, bool remember);

 private:
  struct Cached {
    std::shared_ptr<const TriMesh> mesh;  // keeps the key's address from being reused
    FclGeometryPtr geometry;
  };
  std::map<std::pair<const TriMesh*, ExtraMode>, Cached> meshes_;
};

}  // namespace graspsim::collision_detail
