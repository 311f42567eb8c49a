// The report's sensor marks: each sensor's newest sample at a frame, projected into a snapshot.
#include <gtest/gtest.h>

#include <limits>

#include "grasp/report/sensor_marks.h"
#include "grasp/report/snapshots.h"

namespace graspsim::report {
namespace {

Eigen::Vector2d pixels(const render::CameraView& view, const Vec3& p) {
  const render::PixelPoint px = render::project(view, p);
  return {px.u, px.v};
}

// Sensors: 0 range1d (max 2 m), 1 line scanner (3 rays over 1 rad), 2 switch, 3 scanner3d.
Recording recordingWithSamples() {
  Recording r;
  r.sensors = {{"range", SensorKind::Range1D, 0, 0, 0, 2.0}, {"line", SensorKind::LineScanner, 3, 1.0, 0, 4.0},
               {"touch", SensorKind::Switch}, {"scan", SensorKind::Scanner3D, 0, 0, 4, 4.0}};
  const Pose down = makePose(Vec3(0, 0, 0.5), Vec3(kPi, 0, 0));  // looking along world -z
  r.frames.resize(3);
  auto add = [&](int frame, int sensor, SensorKind kind) -> SensorSample& {
    SensorSample s;
    s.sensor = sensor, s.kind = kind, s.X_WS = down, s.time = 0.01 * frame;
    r.frames[frame].sensors.push_back(s);
    return r.frames[frame].sensors.back();
  };
  add(0, 0, SensorKind::Range1D).range = 0.1;  // older than frame 1's: must not be drawn
  add(0, 3, SensorKind::Scanner3D).points = {0.1f, 0, 0, 0, 0.1f, 0};
  add(1, 0, SensorKind::Range1D).range = 0.4;
  add(1, 1, SensorKind::LineScanner).ranges = {0.5, std::numeric_limits<double>::quiet_NaN(), 0.5};
  add(1, 2, SensorKind::Switch).on = true;
  add(2, 0, SensorKind::Range1D).range = std::numeric_limits<double>::quiet_NaN();
  return r;
}

TEST(SensorMarks, NewestSamplesAreProjectedAtTheirGeometry) {
  const Recording r = recordingWithSamples();
  Eigen::AlignedBox3d focus(Vec3(-0.2, -0.2, 0), Vec3(0.2, 0.2, 0.5));
  const render::CameraView view = snapshotView(focus, 400, 300);
  const SensorMarks at1 = projectSensorMarks(view, r, 1);
  ASSERT_EQ(at1.rays.size(), 3u);  // the range ray and the line scan's two hits
  EXPECT_LT((at1.rays[0].to_px - pixels(view, Vec3(0, 0, 0.1))).norm(), 1e-6);  // 0.4 m down from 0.5 m
  EXPECT_TRUE(at1.rays[0].hit);
  // Line-scan ray 0 at -0.5 rad about the sensor's y: sensor x is world x, sensor z world -z.
  EXPECT_LT((at1.rays[1].to_px - pixels(view, Vec3(0.5 * std::sin(-0.5), 0, 0.5 - 0.5 * std::cos(-0.5)))).norm(), 1e-6);
  ASSERT_EQ(at1.switches.size(), 1u);
  EXPECT_TRUE(at1.switches[0].on);
  ASSERT_EQ(at1.points.size(), 2u);  // frame 0's scan is still the newest at frame 1
  EXPECT_LT((at1.points[0] - pixels(view, Vec3(0.1, 0, 0))).norm(), 1e-3);  // f32 points
  const SensorMarks at2 = projectSensorMarks(view, r, 2);
  EXPECT_FALSE(at2.rays[0].hit);  // nothing in range: drawn out to max_range
  EXPECT_LT((at2.rays[0].to_px - pixels(view, Vec3(0, 0, 0.5 - 2.0))).norm(), 1e-6);
  EXPECT_TRUE(projectSensorMarks(view, Recording{}, 0).empty());
}

}  // namespace
}  // namespace graspsim::report
