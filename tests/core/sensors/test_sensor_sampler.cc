// SensorSampler: each range and switch sensor read at its own rate, once per due time.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/io/scene_xml.h"
#include "core/sensors/sensor_sampler.h"

namespace graspsim {
namespace {

SceneModelPtr scene() {
  return loadSceneString(R"(<graspsim>
    <body name="table" kind="fixed"><geom type="box" size="1 1 0.1" pos="0 0 -0.05"/></body>
    <body name="probe" kind="kinematic" pos="0 0 0.5" rpy="3.14159265358979 0 0">
      <geom type="sphere" radius="0.01"/>
      <sensor name="range" kind="range1d"/>
      <sensor name="line" kind="line_scanner" rays="5" fov="1.2"/>
      <sensor name="scan" kind="scanner3d" width="4" height="3" fov_x="0.4" fov_y="0.3"/>
      <sensor name="touch" kind="switch" rate="7.3"/>
      <sensor name="fast" kind="range1d" rate="5000"/>
    </body>
  </graspsim>)");
}

// Samples per sensor name over `seconds` of updates every `dt`, time a running sum as in a simulation.
std::map<std::string, int> countSamples(const SceneModel& m, double seconds, double dt) {
  SensorSampler sampler(m);
  const SimState s = makeInitialState(m);
  std::map<std::string, int> n;
  const std::vector<int> sensors = sampledSensors(m);
  double t = 0;
  for (long k = 0; k <= std::lround(seconds / dt); ++k, t += dt) {
    sampler.update(s, {}, t);
    sampler.update(s, {}, t);  // a second call at the same time reads nothing new
    for (const SensorSample& x : sampler.take()) ++n[m.sensors[sensors[x.sensor]].name];
  }
  return n;
}

TEST(SensorSampler, EachSensorIsReadAtItsRateOverTheRun) {
  auto m = scene();
  const double T = 2.0, dt = 0.0005;
  const auto n = countSamples(*m, T, dt);
  // Defaults: range1d 100 Hz, line scanner 30 Hz, 3D scanner 10 Hz; readings at t = 0, 1/R, ... T.
  for (auto [name, rate] : {std::pair{"range", 100.0}, {"line", 30.0}, {"scan", 10.0}, {"touch", 7.3}}) {
    EXPECT_NEAR(n.at(name), std::floor(T * rate) + 1, 1.0) << name;
  }
  // Faster than the steps: read once per step, never twice.
  EXPECT_EQ(n.at("fast"), std::lround(T / dt) + 1);
}

TEST(SensorSampler, SamplesCarryTheReadingOfTheirKindAndTheSensorPose) {
  auto m = scene();
  SensorSampler sampler(*m);
  const SimState s = makeInitialState(*m);
  sampler.update(s, {}, 0.0);
  const auto samples = sampler.take();
  ASSERT_EQ(samples.size(), 5u);
  EXPECT_NEAR(samples[0].range, 0.5, 1e-9);  // the table top below the probe
  EXPECT_EQ(samples[1].ranges.size(), 5u);
  EXPECT_EQ(samples[2].points.size(), 4u * 3u * 3u);  // every ray of the 4 x 3 grid hits the table
  EXPECT_FALSE(samples[3].on);
  EXPECT_NEAR(samples[0].X_WS.translation().z(), 0.5, 1e-12);
  EXPECT_NEAR(samples[0].X_WS.linear().col(2).z(), -1.0, 1e-12);  // looking down
  EXPECT_EQ(sampler.latest()[2].points, samples[2].points);
}

TEST(SensorSampler, ASceneWithoutSuchSensorsHasNothingToRead) {
  auto m = loadSceneString(R"(<graspsim><body name="b" kind="fixed"><geom type="sphere" radius="0.1"/>
    <sensor name="cam" kind="camera" fovy="0.5"/></body></graspsim>)");
  SensorSampler sampler(*m);
  EXPECT_TRUE(sampler.empty());
  sampler.update(makeInitialState(*m), {}, 0.0);
  EXPECT_TRUE(sampler.take().empty());
}

TEST(SensorSampler, ARateThatIsNotPositiveAndFiniteIsRefusedNamingIt) {
  for (const char* rate : {"0", "-5", "inf", "nan"}) {
    try {
      loadSceneString(std::string(R"(<graspsim><body name="b" kind="fixed"><geom type="sphere" radius="0.1"/>
        <sensor name="r" kind="range1d" rate=")") + rate + R"("/></body></graspsim>)");
      ADD_FAILURE() << rate << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("rate"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace graspsim
