#include <gtest/gtest.h>

#include "core/mesh/tri_mesh.h"
#include "core/scene/geometry.h"

namespace graspsim {
namespace {

// Axis-aligned box mesh with outward counter-clockwise triangles.
TriMesh boxMesh(const Vec3& size, const Vec3& centre) {
  TriMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(centre + Vec3((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                                       (i & 4 ? 0.5 : -0.5) * size.z()));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

TEST(TriMesh, BoxMeshInertiaEqualsAnalyticBox) {
  const Vec3 size(0.1, 0.2, 0.3), centre(1.0, -2.0, 0.5);
  const SolidProperties sp = solidProperties(boxMesh(size, centre));
  EXPECT_NEAR(sp.volume, size.prod(), 1e-15);
  EXPECT_TRUE(sp.centroid.isApprox(centre, 1e-12));
  const SolidProperties analytic = shapeSolidProperties(BoxShape{size});
  EXPECT_TRUE(sp.inertia_unit.isApprox(analytic.inertia_unit, 1e-9)) << sp.inertia_unit << "\n" << analytic.inertia_unit;
}

TEST(TriMesh, TopologyFindsHolesAndFlippedTriangles) {
  TriMesh m = boxMesh(Vec3::Ones(), Vec3::Zero());
  EXPECT_TRUE(analyzeTopology(m).closed());
  EXPECT_TRUE(analyzeTopology(m).consistentlyOriented());
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  EXPECT_FALSE(analyzeTopology(m).consistentlyOriented());
  m.triangles.pop_back();
  EXPECT_FALSE(analyzeTopology(m).closed());
}

TEST(TriMesh, InsideOutMeshHasNegativeVolumeAndMirrorScaleKeepsOrientation) {
  TriMesh m = boxMesh(Vec3::Ones(), Vec3::Zero());
  m.scale(Vec3(-1, 1, 1));
  EXPECT_GT(solidProperties(m).volume, 0);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  EXPECT_LT(solidProperties(m).volume, 0);
}

TEST(TriMesh, DefectsAreNamed) {
  TriMesh m = boxMesh(Vec3::Ones(), Vec3::Zero());
  EXPECT_EQ(findMeshDefect(m), "");
  m.vertices[3].x() = std::nan("");
  EXPECT_NE(findMeshDefect(m).find("vertex 3"), std::string::npos);
  m = boxMesh(Vec3::Ones(), Vec3::Zero());
  m.triangles[2][1] = 99;
  EXPECT_NE(findMeshDefect(m).find("triangle 2"), std::string::npos);
  EXPECT_NE(findMeshDefect(TriMesh{}).find("empty"), std::string::npos);
}

TEST(Geometry, PrimitiveInertiasMatchTheirMeshedApproximationsLimit) {
  // Capsule = cylinder + sphere in volume; inertia about z is the sum of theirs.
  const CapsuleShape cap{0.02, 0.1};
  const SolidProperties c = shapeSolidProperties(cap);
  const SolidProperties cyl = shapeSolidProperties(CylinderShape{0.02, 0.1});
  const SolidProperties sph = shapeSolidProperties(SphereShape{0.02});
  EXPECT_NEAR(c.volume, cyl.volume + sph.volume, 1e-15);
  EXPECT_NEAR(c.inertia_unit(2, 2), cyl.inertia_unit(2, 2) + sph.inertia_unit(2, 2), 1e-15);
  EXPECT_TRUE(isPhysicalInertia(c.inertia_unit));
}

TEST(Geometry, CombineUsesParallelAxisTheorem) {
  MassProperties a{1.0, Vec3(1, 0, 0), Mat3::Zero()}, b{1.0, Vec3(-1, 0, 0), Mat3::Zero()};
  const MassProperties ab = combine(a, b);
  EXPECT_NEAR(ab.mass, 2.0, 1e-15);
  EXPECT_TRUE(ab.com.isZero(1e-15));
  EXPECT_NEAR(ab.inertia(1, 1), 2.0, 1e-15);
  EXPECT_NEAR(ab.inertia(2, 2), 2.0, 1e-15);
  EXPECT_NEAR(ab.inertia(0, 0), 0.0, 1e-15);
}

}  // namespace
}  // namespace graspsim
