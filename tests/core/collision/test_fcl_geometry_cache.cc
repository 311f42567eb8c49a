// The FCL geometry cache behind CollisionWorld (core/collision/fcl_shapes.h): a scene mesh's tree is
// built once while the mesh lives, however many worlds (caches) are built from the scene, and never
// handed to another mesh, not even one made at a freed mesh's address.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/collision/fcl_shapes.h"

namespace graspsim::collision_detail {
namespace {

std::shared_ptr<const TriMesh> tetrahedron(double size) {
  auto m = std::make_shared<TriMesh>();
  m->vertices = {Vec3(0, 0, 0), Vec3(size, 0, 0), Vec3(0, size, 0), Vec3(0, 0, size)};
  m->triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

MeshShape shapeOf(std::shared_ptr<const TriMesh> mesh) {
  MeshShape shape;
  shape.mesh = std::move(mesh);
  shape.source = "test tetrahedron";
  return shape;
}

double boundingRadius(const FclGeometryPtr& g) {
  g->computeLocalAABB();
  return g->aabb_radius;
}

TEST(FclGeometryCache, WorldsBuiltFromOneSceneShareEachMeshTree) {
  const auto mesh = tetrahedron(0.1);
  FclGeometryCache first, second;
  const FclGeometryPtr a = first.make(shapeOf(mesh), ExtraMode::Surface, true);
  EXPECT_EQ(second.make(shapeOf(mesh), ExtraMode::Surface, true), a) << "a second world builds no second tree";
  EXPECT_NE(second.make(shapeOf(mesh), ExtraMode::Convex, true), a) << "a polytope is not a tree";
  EXPECT_NE(second.make(shapeOf(mesh), ExtraMode::Surface, false), a) << "extra geometry gets its own";
  EXPECT_NE(second.make(shapeOf(tetrahedron(0.1)), ExtraMode::Surface, true), a) << "an equal mesh is another mesh";
}

TEST(FclGeometryCache, MeshMadeAfterAnotherDiedGetsItsOwnTree) {
  FclGeometryCache cache_of_a_world_that_lives_on;
  std::weak_ptr<const TriMesh> gone;
  {
    const auto small = tetrahedron(0.01);
    gone = small;
    FclGeometryCache cache;
    EXPECT_NEAR(boundingRadius(cache.make(shapeOf(small), ExtraMode::Surface, true)), 0.01 * std::sqrt(3.0) / 2,
                1e-9);
  }
  ASSERT_TRUE(gone.expired());
  // Whatever address the new mesh gets (the freed one is likely), its tree is its own.
  const auto large = tetrahedron(1.0);
  FclGeometryCache cache;
  EXPECT_NEAR(boundingRadius(cache.make(shapeOf(large), ExtraMode::Surface, true)), std::sqrt(3.0) / 2, 1e-9);
}

}  // namespace
}  // namespace graspsim::collision_detail
