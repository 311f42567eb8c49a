// Concave meshes stay concave on every engine: the database mug's handle (a D-shaped tube) has a
// hole a probe passes through without touching the mug, while a probe pushed into the handle's
// material touches it; a probe inside the mug's cavity touches nothing either. MuJoCo collides every mesh geom as its convex hull, so this holds
// there only through the convex decomposition of core/physics/mjcf_layout.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/mesh/triangle_distance.h"
#include "tests/core/physics/engine_rig.h"

namespace graspsim {
namespace {

using test::EngineRig;

// The handle (assets/generator/objects.cc, mugHandle): an elliptical tube section (4.5 mm
// radially, 6.5 mm along y) swept along a half circle of radius 25 mm in the x-z plane, bulging
// out along +x from the mug's wall; its hole is ~20 mm wide between the wall and the tube.
constexpr double kProbeRadius = 0.005;          // [m] through the hole
constexpr double kMaterialProbeRadius = 0.003;  // [m] into the material

const TriMesh& meshOf(const Body& mug, const char* geometry) {
  for (const Geometry& g : mug.geometries)
    if (g.name == geometry) return *std::get<MeshShape>(g.shape).mesh;
  throw std::runtime_error(std::string("the mug has no geometry ") + geometry);
}

// Midway between the wall's outside and the tube's inside, at the handle's mid height (mug
// frame; the generator's meshes share the mug's frame).
Vec3 holeCentre(const Body& mug) {
  const Eigen::AlignedBox3d handle = meshOf(mug, "handle").bounds();
  const double z = handle.center().z(), wall = meshOf(mug, "body").bounds().max().x();
  double tube = handle.max().x();
  for (const Vec3& v : meshOf(mug, "handle").vertices)
    if (std::abs(v.z() - z) < 0.002 && v.x() > wall) tube = std::min(tube, v.x());
  return Vec3(0.5 * (wall + tube), 0, z);
}

// The handle's outermost point.
Vec3 handleOutside(const Body& mug) {
  const Eigen::AlignedBox3d handle = meshOf(mug, "handle").bounds();
  return Vec3(handle.max().x(), 0, handle.center().z());
}

// Distance from p (mug frame) to the mug's surface, over every triangle of every mesh geometry.
double distanceToSurface(const Body& mug, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Geometry& g : mug.geometries) {
    const TriMesh& m = *std::get<MeshShape>(g.shape).mesh;
    const Vec3 p_G = g.X_BG.inverse() * p;
    for (const auto& t : m.triangles)
      best = std::min(best, (closestPointOnTriangle(p_G, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]) - p_G).norm());
  }
  return best;
}

const Body& databaseMug() {
  static const SceneModelPtr model = loadSceneString(test::scene("<include file=\"mug.xml\"/>"), "<test>", test::kObjects);
  return model->bodies[0];
}

// The mug at the origin, weightless and free, and a kinematic sphere probe.
std::string probeScene(const Vec3& at, double radius) {
  char probe[300];
  std::snprintf(probe, sizeof probe,
                R"(<body name="probe" kind="kinematic" pos="%.17g %.17g %.17g"><geom type="sphere" radius="%.17g"/></body>)",
                at.x(), at.y(), at.z(), radius);
  return test::scene(std::string(test::kNoGravity) + "<include file=\"mug.xml\"/>" + probe);
}

// Contacts between the probe and the mug over a run.
struct ProbeContacts {
  size_t points = 0;      // summed over the steps
  double depth = 0;       // [m] deepest
  double force = 0;       // [N] largest normal force of one point
};

void collect(const EngineRig& rig, ProbeContacts& out) {
  for (const Contact& c : rig.contacts()) {
    const int probe = rig.body("probe"), mug = rig.body("mug");
    if (!((c.body_a == probe && c.body_b == mug) || (c.body_a == mug && c.body_b == probe))) continue;
    ++out.points;
    out.depth = std::max(out.depth, c.depth);
    out.force = std::max(out.force, c.normal_force);
  }
}

class HollowMug : public ::testing::TestWithParam<std::string> {};

TEST_P(HollowMug, ProbeThroughTheHoleTouchesNothing) {
  const Vec3 start = holeCentre(databaseMug()) - Vec3(0, 0.03, 0), travel(0, 0.06, 0);  // [m] through the hole along y
  EngineRig rig(GetParam(), probeScene(start, kProbeRadius));
  const double margin = rig.engine().config().contact.margin;
  for (int k = 0; k <= 60; ++k) {  // the premise: the path clears the surface by more than the margin
    const Vec3 p = start + travel * (k / 60.0);
    ASSERT_GT(distanceToSurface(rig.model().bodies[rig.body("mug")], p), kProbeRadius + 2 * margin) << p.transpose();
  }
  rig.moveKinematic("probe", Twist{travel / 0.3, Vec3::Zero()});
  ProbeContacts seen;
  const Vec3 mug_at = rig.state("mug").X_WB.translation();
  for (int i = 0; i < 600; ++i) {  // 0.3 s at 0.5 ms
    rig.step();
    collect(rig, seen);
  }
  EXPECT_NEAR(rig.state("probe").X_WB.translation().y(), 0.03, 1e-6) << "[m] the probe should have passed through";
  EXPECT_EQ(seen.points, 0u) << "deepest " << seen.depth << " m: the handle's hole is filled";
  EXPECT_LT((rig.state("mug").X_WB.translation() - mug_at).norm(), 1e-9) << "[m] the probe pushed the mug";
  std::printf("%s: %zu probe contacts through the hole, deepest %.3g m\n", GetParam().c_str(), seen.points, seen.depth);
}

TEST_P(HollowMug, ProbeInTheHandlesMaterialTouchesIt) {
  // Centred 1 mm outside the handle's outer surface: the probe overlaps the material by 2 mm
  // (from outside: a triangle-surface engine sees no contact from a centre behind the surface).
  const Vec3 at = handleOutside(databaseMug()) + Vec3(0.001, 0, 0);
  EngineRig rig(GetParam(), probeScene(at, kMaterialProbeRadius));
  ASSERT_NEAR(distanceToSurface(rig.model().bodies[rig.body("mug")], at), 0.001, 2e-4) << "[m] the premise";
  rig.step();
  ProbeContacts seen;
  collect(rig, seen);
  EXPECT_GE(seen.points, 1u);
  EXPECT_NEAR(seen.depth, 0.002, 0.0005) << "[m] deepest point";
  std::printf("%s: %zu probe contacts in the handle, deepest %.3g m, largest normal force %.3g N\n", GetParam().c_str(),
              seen.points, seen.depth, seen.force);
}

TEST_P(HollowMug, ProbeInTheCavityTouchesNothing) {
  const Eigen::AlignedBox3d body = meshOf(databaseMug(), "body").bounds();
  const Vec3 at(body.center().x(), body.center().y(), 0.05);  // [m] on the axis, halfway up the cavity
  const double radius = 0.01;                                // [m] the cavity is 70 mm across
  EngineRig rig(GetParam(), probeScene(at, radius));
  ASSERT_GT(distanceToSurface(rig.model().bodies[rig.body("mug")], at), radius + 2 * rig.engine().config().contact.margin);
  ProbeContacts seen;
  for (int i = 0; i < 20; ++i) {
    rig.step();
    collect(rig, seen);
  }
  EXPECT_EQ(seen.points, 0u) << "deepest " << seen.depth << " m: the mug's cavity is filled";
  std::printf("%s: %zu probe contacts in the cavity, deepest %.3g m\n", GetParam().c_str(), seen.points, seen.depth);
}

INSTANTIATE_TEST_SUITE_P(Engines, HollowMug, ::testing::ValuesIn(availableEngines()),
                         [](const auto& info) { return info.param; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(HollowMug);

}  // namespace
}  // namespace graspsim
