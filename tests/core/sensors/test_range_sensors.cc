// Range sensors and the on/off switch against analytic geometry.
#include <gtest/gtest.h>

#include "core/io/scene_xml.h"
#include "core/physics/contact.h"
#include "core/sensors/ray_cast.h"

namespace graspsim {
namespace {

SceneModelPtr scene() {
  return loadSceneString(R"(<graspsim>
    <body name="table" kind="fixed"><geom type="box" size="1 1 0.1" pos="0 0 -0.05"/></body>
    <body name="ball" kind="rigid" density="1000" pos="0.2 0 0.05"><geom type="sphere" radius="0.05"/></body>
    <body name="can" kind="rigid" density="1000" pos="-0.2 0 0.06"><geom type="cylinder" radius="0.03" length="0.12"/></body>
    <body name="bar" kind="rigid" density="1000" pos="0 0.25 0.02"><geom type="capsule" radius="0.02" length="0.1" rpy="0 1.5707963 0"/></body>
    <body name="probe" kind="kinematic" pos="0 0 0.5" rpy="3.14159265358979 0 0">
      <geom type="sphere" radius="0.01"/>
      <sensor name="range" kind="range1d" max_range="2"/>
      <sensor name="line" kind="line_scanner" rays="5" fov="1.2"/>
      <sensor name="scan" kind="scanner3d" width="8" height="6" fov_x="0.4" fov_y="0.3"/>
      <sensor name="touch" kind="switch" threshold="0.5"/>
    </body>
  </graspsim>)");
}

TEST(RangeSensors, OneDimensionalRangeMeasuresDistanceToWhatIsBelow) {
  auto m = scene();
  SimState s = makeInitialState(*m);
  EXPECT_NEAR(readRange1D(*m, s, m->sensor("range")), 0.5, 1e-12);  // the table top, not its own sphere
  for (auto [x, y, expected] : {std::tuple{0.2, 0.0, 0.5 - 0.10}, {-0.2, 0.0, 0.5 - 0.12}, {0.0, 0.25, 0.5 - 0.04}}) {
    setFloatingPose(*m, s, m->frame("probe"), makePose(Vec3(x, y, 0.5), Vec3(kPi, 0, 0)));
    EXPECT_NEAR(readRange1D(*m, s, m->sensor("range")), expected, 1e-9) << x << " " << y;
  }
  setFloatingPose(*m, s, m->frame("probe"), makePose(Vec3(0, 0, 3.0), Vec3(kPi, 0, 0)));
  EXPECT_TRUE(std::isnan(readRange1D(*m, s, m->sensor("range"))));  // beyond max_range
}

TEST(RangeSensors, LineScannerRaysHitTheTableAtHeightOverCosine) {
  auto m = scene();
  SimState s = makeInitialState(*m);
  const auto r = readLineScan(*m, s, m->sensor("line"));
  ASSERT_EQ(r.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    const double a = -0.6 + 0.3 * i;
    EXPECT_NEAR(r[i], 0.5 / std::cos(a), 1e-9) << i;
  }
}

TEST(RangeSensors, ScannerDepthIsCameraZOfThePlaneAndPointsLieOnIt) {
  auto m = scene();
  SimState s = makeInitialState(*m);
  std::vector<Vec3> points;
  const auto depth = readScanner3D(*m, s, m->sensor("scan"), &points);
  ASSERT_EQ(depth.size(), 48u);
  for (double d : depth) EXPECT_NEAR(d, 0.5, 1e-9);  // a plane facing the sensor: constant camera z
  ASSERT_EQ(points.size(), 48u);
  for (const Vec3& p : points) EXPECT_NEAR(p.z(), 0.0, 1e-9);
}

TEST(Switch, OnWhenItsBodyIsPressedAboveThreshold) {
  auto m = scene();
  Contact c;
  c.body_a = m->body("probe");
  c.body_b = m->body("ball");
  c.normal_force = 0.2;
  EXPECT_FALSE(readSwitch(*m, m->sensor("touch"), {c}));
  c.normal_force = 0.8;
  EXPECT_TRUE(readSwitch(*m, m->sensor("touch"), {c}));
  c.body_a = m->body("can");  // someone else's contact
  EXPECT_FALSE(readSwitch(*m, m->sensor("touch"), {c}));
}

}  // namespace
}  // namespace graspsim
