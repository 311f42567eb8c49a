// The tactile model on synthetic contacts (engine-independent): force conservation, spread,
// saturation, low-pass and frame rate.
#include <gtest/gtest.h>

#include "core/sensors/tactile_array.h"
#include "tests/core/sensors/tactile_test_scene.h"

namespace graspsim {
namespace {

TEST(TactileArray, PointLoadIsConservedAndBlurred) {
  auto m = padScene("tau='0'");
  SimState s = makeInitialState(*m);
  TactileSystem tactile(*m);
  tactile.update(s, {pressOnPad(*m, Vec3(0.0012, -0.0007, 0), 2.0)}, 0.001);
  const TactileFrame& f = tactile.arrays()[0].frame();
  EXPECT_NEAR(f.total_force, 2.0, 0.02);  // 1%: well inside the pad, nothing falls off
  EXPECT_GT(f.active_cells, 4);
  const float peak = *std::max_element(f.pressure.begin(), f.pressure.end());
  EXPECT_LT(peak * tactile.arrays()[0].cellArea(), 0.5 * f.total_force) << "a point load must not light one cell";
  EXPECT_NEAR(f.centroid_P.x(), 0.0012, 3e-4);
  EXPECT_NEAR(f.centroid_P.y(), -0.0007, 3e-4);
}

TEST(TactileArray, LoadsOnOtherFacesOrPullingAreIgnored) {
  auto m = padScene("tau='0'");
  SimState s = makeInitialState(*m);
  TactileSystem tactile(*m);
  Contact below = pressOnPad(*m, Vec3(0, 0, -0.02), 2.0);  // far under the surface: another face
  Contact pulling = pressOnPad(*m, Vec3(0, 0, 0), 2.0);
  pulling.n_W = -pulling.n_W;  // the force on the pad points out of it: not a press
  tactile.update(s, {below, pulling}, 0.001);
  EXPECT_EQ(tactile.arrays()[0].frame().total_force, 0.0);
}

TEST(TactileArray, SaturatesAtMaxPressure) {
  auto m = padScene("tau='0' max_pressure='1000'");
  SimState s = makeInitialState(*m);
  TactileSystem tactile(*m);
  tactile.update(s, {pressOnPad(*m, Vec3::Zero(), 100.0)}, 0.001);
  const TactileFrame& f = tactile.arrays()[0].frame();
  EXPECT_LE(*std::max_element(f.pressure.begin(), f.pressure.end()), 1000.0f);
  EXPECT_LT(f.total_force, 100.0);
}

TEST(TactileArray, LowPassFollowsFirstOrderResponse) {
  auto m = padScene("tau='0.1'");
  SimState s = makeInitialState(*m);
  TactileSystem tactile(*m);
  const double dt = 0.001;
  tactile.update(s, {}, dt);  // start from zero
  for (int i = 0; i < 100; ++i) tactile.update(s, {pressOnPad(*m, Vec3::Zero(), 1.0)}, dt);
  // After one time constant: 1 - (tau/(tau+dt))^100 ~ 1 - e^-1.
  const double expected = 1.0 - std::pow(0.1 / 0.101, 100);
  EXPECT_NEAR(tactile.arrays()[0].frame().total_force, expected, 0.01);
}

TEST(TactileArray, FrameRateHoldsOutputBetweenFrames) {
  auto m = padScene("tau='0' frame_rate='30'");
  SimState s = makeInitialState(*m);
  TactileSystem tactile(*m);
  int changes = 0;
  double last = -1;
  for (int i = 0; i < 1000; ++i) {  // one second at 1 kHz, with a changing load
    s.time = (i + 1) * 0.001;
    tactile.update(s, {pressOnPad(*m, Vec3::Zero(), 1.0 + i * 0.001)}, 0.001);
    const double now = tactile.arrays()[0].frame().total_force;
    if (now != last) ++changes, last = now;
  }
  EXPECT_NEAR(changes, 30, 1);
}

}  // namespace
}  // namespace graspsim
