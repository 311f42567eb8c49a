// The view-cone bounding volume (docs/method.md, step 1.3) against an independent construction:
// the camera's rays through the contour's vertices cut by horizontal planes (Eigen's line-plane
// intersection). Centred on the optical axis the cone only shrinks about the contour's centroid;
// off-centre it leans towards the nadir and leaves the prism.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "grasp/planning/bounding_volume.h"

namespace graspsim {
namespace {

const Vec3 kCamera(0, 0, 1.0);  // assets/environment/overhead_camera.xml: 1 m above the table centre
constexpr double kZmax = 0.10;  // [m]

Contour2D rectangle(Vec2 c, double w, double h) {
  Contour2D r;
  for (const Vec2& d : {Vec2(-w / 2, -h / 2), Vec2(w / 2, -h / 2), Vec2(w / 2, h / 2), Vec2(-w / 2, h / 2)}) r.points.push_back(c + d);
  return r;
}

BoundingVolume volume(BoundingVolumeKind kind, const Contour2D& contour) {
  BoundingVolume v;
  v.kind = kind;
  v.contour = contour;
  v.zmax = kZmax;
  v.camera_W = kCamera;
  return v;
}

// Where the camera's ray through table point p crosses the plane at height z.
Vec2 rayAtHeight(const Vec2& p, double z) {
  const Eigen::ParametrizedLine<double, 3> ray = Eigen::ParametrizedLine<double, 3>::Through(kCamera, Vec3(p.x(), p.y(), 0));
  const Eigen::Hyperplane<double, 3> plane(Vec3::UnitZ(), -z);
  return ray.intersectionPoint(plane).head<2>();
}

// Whether q lies inside (or on) the counter-clockwise convex polygon c.
bool insideConvex(const Contour2D& c, const Vec2& q) {
  for (size_t i = 0; i < c.points.size(); ++i) {
    const Vec2& a = c.points[i];
    const Vec2& b = c.points[(i + 1) % c.points.size()];
    if (cross2(b - a, q - a) < -1e-12) return false;
  }
  return true;
}

// Volume of a closed, outward-oriented triangle mesh (divergence theorem).
double meshVolume(const TriMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6;
  return v;
}

TEST(ViewCone, CrossSectionsAreTheCameraRaysThroughTheContour) {
  for (const Vec2& centre : {Vec2(0, 0), Vec2(0.25, 0.12), Vec2(-0.1, -0.2)}) {
    const BoundingVolume cone = volume(BoundingVolumeKind::ViewCone, rectangle(centre, 0.06, 0.04));
    for (double z : {0.0, 0.03, 0.07, kZmax}) {
      const Contour2D section = cone.crossSection(z);
      ASSERT_EQ(section.points.size(), 4u);
      for (size_t i = 0; i < 4; ++i)
        EXPECT_LT((section.points[i] - rayAtHeight(cone.contour.points[i], z)).norm(), 1e-12) << "z " << z << " vertex " << i;
    }
  }
}

TEST(ViewCone, CentredItSharesThePrismsAxisAndLiesInsideIt) {
  const Contour2D base = rectangle(Vec2(0, 0), 0.06, 0.04);
  const BoundingVolume cone = volume(BoundingVolumeKind::ViewCone, base);
  const BoundingVolume prism = volume(BoundingVolumeKind::Prism, base);
  for (double z : {0.0, 0.05, kZmax}) {
    const Contour2D c = cone.crossSection(z), p = prism.crossSection(z);
    EXPECT_LT((c.centroid() - p.centroid()).norm(), 1e-12) << "no lean on the optical axis";
    for (const Vec2& q : c.points) EXPECT_TRUE(insideConvex(p, q)) << "z " << z;
    EXPECT_NEAR(c.area(), p.area() * std::pow(1 - z / kCamera.z(), 2), 1e-12);
  }
}

TEST(ViewCone, OffCentreItLeansTowardsTheNadirAndLeavesThePrism) {
  const Vec2 centre(0.25, 0.12);
  const Contour2D base = rectangle(centre, 0.06, 0.04);
  const BoundingVolume cone = volume(BoundingVolumeKind::ViewCone, base);
  const BoundingVolume prism = volume(BoundingVolumeKind::Prism, base);
  const Contour2D top = cone.crossSection(kZmax);
  // The top's centroid is the ray through the base's centroid: moved towards the nadir by
  // zmax / h of the offset (2.8 cm here), so the cone is not the prism.
  EXPECT_LT((top.centroid() - rayAtHeight(centre, kZmax)).norm(), 1e-12);
  EXPECT_NEAR((top.centroid() - centre).norm(), centre.norm() * kZmax / kCamera.z(), 1e-12);
  int outside = 0;
  for (const Vec2& q : top.points) outside += !insideConvex(prism.crossSection(kZmax), q);
  EXPECT_GE(outside, 1) << "the leaning top leaves the prism on the side of the optical axis";
  // Both closed meshes hold their exact volumes: the prism A zmax, the cone's frustum less.
  const double A = base.area(), h = kCamera.z();
  EXPECT_NEAR(meshVolume(prism.mesh()), A * kZmax, 1e-12);
  EXPECT_NEAR(meshVolume(cone.mesh()), A * h / 3 * (1 - std::pow(1 - kZmax / h, 3)), 1e-12);
  double pieces = 0;
  for (const TriMesh& piece : cone.convexPieces()) pieces += meshVolume(piece);
  EXPECT_NEAR(pieces, meshVolume(cone.mesh()), 1e-12) << "the collision pieces are the same solid";
}

}  // namespace
}  // namespace graspsim
