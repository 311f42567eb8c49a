// Sensors sampled while a simulation steps, on every engine: a 1D range over a box reads its
// distance, a fingertip switch follows the engine's contacts.
#include <gtest/gtest.h>

#include "core/sim/recording.h"
#include "tests/core/sim/sim_fixtures.h"

namespace graspsim {
namespace {

using testing::ControlledRun;
using testing::handScene;

class SensorSamplingOn : public ::testing::TestWithParam<std::string> {};

// The newest sample of the named sensor.
const SensorSample& newest(const SensorSampler& sampler, const SceneModel& m, const std::string& name) {
  const std::vector<int> order = sampledSensors(m);
  for (size_t i = 0; i < order.size(); ++i)
    if (m.sensors[order[i]].name == name) return sampler.latest()[i];
  throw std::runtime_error("no sampled sensor " + name);
}

TEST_P(SensorSamplingOn, RangeOverABoxReadsItsDistance) {
  auto model = loadSceneString(handScene(
      "<body name='block' kind='fixed'><geom type='box' size='0.06 0.06 0.08' pos='0.25 0 0.04'/></body>"
      "<frame name='probe' pos='0.25 0 0.5' rpy='3.14159265358979 0 0'><sensor name='r' kind='range1d'/></frame>"));
  ControlledRun run(model, GetParam());
  SensorSampler sampler(*model);
  SteppingLoop loop(run.sim, run.pd, &run.tactile, LoopTiming{0.001, 0});
  loop.setSensorSampler(&sampler);
  ASSERT_NE(loop.runSteps(100, [](double) {}), LoopEnd::Failed);  // 50 ms: samples at 0, 10, ... 50 ms
  EXPECT_EQ(sampler.take().size(), 6u);  // k = 0..5: the first step reads the one due at t = 0
  EXPECT_NEAR(newest(sampler, *model, "r").range, 0.5 - 0.08, 1e-6);
}

// A switch on every finger link, read every step (rate above 1/dt), so its newest sample is of
// the last step's contacts: each must be on exactly when its link presses on the post, with the
// hand open (some links free) and closed on the post (links of every finger pressing).
TEST_P(SensorSamplingOn, FingerSwitchesFollowTheEngineContacts) {
  const std::vector<std::string> links = {"sdh_f1_proximal", "sdh_f1_distal", "sdh_f2_proximal",
                                          "sdh_f2_distal", "sdh_thumb_proximal", "sdh_thumb_distal"};
  std::string extra = "<body name='post' kind='fixed' material='plastic'><geom type='cylinder' radius='0.03' length='0.14' pos='0 0 0.07'/></body>";
  for (const auto& l : links)
    extra += "<sensor name='" + l + "_switch' kind='switch' parent='" + l + "' target='post' threshold='0.01' rate='5000'/>";
  auto model = loadSceneString(handScene(extra));
  ControlledRun run(model, GetParam());
  const SceneModel& m = *model;
  SensorSampler sampler(m);
  SteppingLoop loop(run.sim, run.pd, &run.tactile, LoopTiming{0.001, 0});
  loop.setSensorSampler(&sampler);
  auto runFor = [&](double seconds) { return loop.runSteps(std::lround(seconds / run.sim.dt()), [](double) {}) != LoopEnd::Failed; };
  auto pressing = [&](const std::string& link) {
    for (const Contact& c : run.sim.contacts())
      if (c.normal_force > 0.01 && ((c.body_a == m.body("post") && c.body_b == m.body(link)) ||
                                    (c.body_b == m.body("post") && c.body_a == m.body(link))))
        return true;
    return false;
  };
  run.pd.setReference(m.joint("sdh_knuckle"), kPi / 3);
  ASSERT_TRUE(runFor(0.3));
  int off = 0;  // the 14 cm post already reaches between the proximal links; the distal ones are free
  for (const auto& l : links) {
    EXPECT_EQ(newest(sampler, m, l + "_switch").on, pressing(l)) << l << ", hand open";
    off += !newest(sampler, m, l + "_switch").on;
  }
  EXPECT_GE(off, 1) << "some link of the open hand is free";
  for (const char* f : {"f1", "f2", "thumb"}) run.pd.setReference(m.joint(std::string("sdh_") + f + "_proximal_joint"), 1.2);
  ASSERT_TRUE(runFor(2.5));
  int on = 0;
  for (const auto& l : links) {
    EXPECT_EQ(newest(sampler, m, l + "_switch").on, pressing(l)) << l;
    on += newest(sampler, m, l + "_switch").on;
  }
  EXPECT_GE(on, 3) << "the closed hand holds the post with at least one link per finger";
}

INSTANTIATE_TEST_SUITE_P(Engines, SensorSamplingOn, ::testing::ValuesIn(availableEngines()),
                         [](const auto& info) { return info.param; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(SensorSamplingOn);

}  // namespace
}  // namespace graspsim
