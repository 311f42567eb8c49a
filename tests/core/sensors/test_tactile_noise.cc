// The tactile readings' imperfections (core/sensors/tactile_noise.h) on synthetic contacts: noise
// statistics, bit-identical streams per seed, quantisation steps, the noise floor, fixed offsets
// and dead cells; and the real DSA's 30 Hz frames, held in between.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/sensors/tactile_array.h"
#include "tests/core/sensors/tactile_test_scene.h"

namespace graspsim {
namespace {

constexpr double kUniformPa = 50e3;  // the even load's pressure: far above noise, far below saturation

// Four contacts at the corners of a square larger than the pad: the patch model spreads their
// load evenly, so every cell's ideal pressure is exactly kUniformPa.
ContactList evenLoad(const SceneModel& m) {
  const double half = 0.05, total = kUniformPa * (2 * half) * (2 * half);
  ContactList c;
  for (const Vec3& p : {Vec3(-half, -half, 0), Vec3(half, -half, 0), Vec3(half, half, 0), Vec3(-half, half, 0)})
    c.push_back(pressOnPad(m, p, total / 4));
  return c;
}

// Every cell reading of `frames` frames under `contacts`.
std::vector<float> readings(const SceneModel& m, uint64_t seed, const ContactList& contacts, int frames) {
  SimState s = makeInitialState(m);
  TactileSystem tactile(m, seed);
  std::vector<float> all;
  for (int k = 0; k < frames; ++k) {
    s.time = (k + 1) * 0.001;
    tactile.update(s, contacts, 0.001);
    const auto& p = tactile.arrays()[0].frame().pressure;
    all.insert(all.end(), p.begin(), p.end());
  }
  return all;
}

TEST(TactileNoise, EvenLoadReadsExactlyWithoutNoise) {
  auto m = padScene("tau='0'");
  for (float p : readings(*m, 1, evenLoad(*m), 1)) ASSERT_NEAR(p, kUniformPa, 1e-2);
}

TEST(TactileNoise, NoiseHasZeroMeanAndTheGivenStandardDeviation) {
  const double sigma = 500;
  auto m = padScene("tau='0' noise='500'");
  const std::vector<float> r = readings(*m, 3, evenLoad(*m), 200);  // 84 cells x 200 frames
  double sum = 0, sum2 = 0;
  for (float p : r) sum += p - kUniformPa, sum2 += (p - kUniformPa) * (p - kUniformPa);
  const double n = r.size(), mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * sigma / std::sqrt(n));  // 4 standard errors: ~15 Pa
  EXPECT_NEAR(sd, sigma, 0.03 * sigma);               // the std-dev's own error is ~0.5 %
}

TEST(TactileNoise, SameSeedIsBitIdenticalAnotherSeedDiffers) {
  auto m = padScene("tau='0' noise='300' offset='200' dead_fraction='0.1'");
  const ContactList load = evenLoad(*m);
  const std::vector<float> a = readings(*m, 42, load, 20), b = readings(*m, 42, load, 20), c = readings(*m, 43, load, 20);
  EXPECT_EQ(a, b);
  int differ = 0;
  for (size_t k = 0; k < a.size(); ++k) differ += a[k] != c[k];
  EXPECT_GT(differ, int(0.8 * a.size()));
}

TEST(TactileNoise, ResetReplaysTheSameStream) {
  auto m = padScene("tau='0' noise='300' offset='100'");
  SimState s = makeInitialState(*m);
  TactileSystem tactile(*m, 5);
  tactile.update(s, evenLoad(*m), 0.001);
  const std::vector<float> first = tactile.arrays()[0].frame().pressure;
  tactile.update(s, evenLoad(*m), 0.001);
  tactile.reset();
  tactile.update(s, evenLoad(*m), 0.001);
  EXPECT_EQ(tactile.arrays()[0].frame().pressure, first);
}

TEST(TactileNoise, TwelveBitsQuantiseToMaxPressureOver4095) {
  auto m = padScene("tau='0' bits='12'");
  auto ideal = padScene("tau='0'");
  const Contact load = pressOnPad(*m, Vec3(0.0011, 0.0004, 0), 3.0);  // a blurred spot: many different values
  const std::vector<float> q = readings(*m, 1, {load}, 1), exact = readings(*ideal, 1, {pressOnPad(*ideal, load.p_W, 3.0)}, 1);
  const double step = 250e3 / 4095;
  int nonzero = 0;
  for (size_t k = 0; k < q.size(); ++k) {
    EXPECT_NEAR(q[k] / step, std::round(q[k] / step), 1e-3) << "cell " << k;
    EXPECT_LE(std::abs(q[k] - exact[k]), 0.5 * step + 1e-2) << "cell " << k;
    nonzero += q[k] > 0;
  }
  EXPECT_GT(nonzero, 10);
}

// An untouched pad with noise sigma: without a floor, about a third of its cells read above the
// 100 Pa active threshold every frame; a floor of 4 sigma lights one cell in ~30 000.
TEST(TactileNoise, AFloorOfFourSigmaKeepsUntouchedCellsDark) {
  auto noisy = padScene("tau='0' noise='250'");
  auto floored = padScene("tau='0' noise='250' threshold='1000'");
  auto lit = [](const std::vector<float>& r) {
    int n = 0;
    for (float p : r) n += p > TactileArray::active_threshold;
    return n / double(r.size());
  };
  EXPECT_NEAR(lit(readings(*noisy, 9, {}, 500)), 0.345, 0.02);  // P(N > 0.4 sigma) = 0.345
  EXPECT_LT(lit(readings(*floored, 9, {}, 500)), 2e-4);         // P(N > 4 sigma) = 3.2e-5; 42 000 cells
}

TEST(TactileNoise, OffsetsAreFixedAndDeadCellsReadZero) {
  auto m = padScene("tau='0' offset='400' dead_fraction='0.25'");
  const std::vector<float> r = readings(*m, 11, evenLoad(*m), 3);
  const size_t n = r.size() / 3;
  int dead = 0;
  double sum2 = 0;
  for (size_t k = 0; k < n; ++k) {
    EXPECT_EQ(r[k], r[n + k]);  // no noise: the same every frame
    EXPECT_EQ(r[k], r[2 * n + k]);
    if (r[k] == 0) ++dead;
    else sum2 += (r[k] - kUniformPa) * (r[k] - kUniformPa);
  }
  EXPECT_GE(dead, 10);  // 84 cells x 0.25 = 21 expected, std-dev 4
  EXPECT_LE(dead, 32);
  EXPECT_NEAR(std::sqrt(sum2 / (n - dead)), 400, 120);  // ~63 cells: the std-dev's error is ~9 %
}

// The real DSA's 30 Hz: a new frame every 1/30 s of simulated time (within a step), the output
// held in between even though the load changes every step.
TEST(TactileFrameRate, ThirtyHertzUpdatesOnTimeAndHoldsBetween) {
  auto m = padScene("tau='0' frame_rate='30'");
  SimState s = makeInitialState(*m);
  TactileSystem tactile(*m);
  const double dt = 0.001;
  std::vector<double> frame_times;
  TactileFrame last = tactile.arrays()[0].frame();  // the empty frame before any
  for (int i = 0; i < 1000; ++i) {
    s.time = (i + 1) * dt;
    tactile.update(s, {pressOnPad(*m, Vec3::Zero(), 1.0 + i * 0.001)}, dt);
    const TactileFrame& f = tactile.arrays()[0].frame();
    if (f.time != last.time) frame_times.push_back(f.time);
    else EXPECT_EQ(f.pressure, last.pressure) << "changed between frames at t = " << s.time;
    last = f;
  }
  ASSERT_GE(frame_times.size(), 29u);
  for (size_t k = 0; k < frame_times.size(); ++k)
    EXPECT_NEAR(frame_times[k], (k + 1) / 30.0, dt + 1e-9) << "frame " << k;
  // The frame is the load at its own time: 1 + 0.001 i N at step i.
  EXPECT_NEAR(last.total_force, 1.0 + (frame_times.back() / dt - 1) * 0.001, 0.02);
}

// Other resolutions conserve a point load well inside the pad and put its centroid there.
void expectPointLoadConserved(const std::string& pad, const Vec3& at) {
  auto m = padScene("tau='0'", pad);
  SimState s = makeInitialState(*m);
  TactileSystem tactile(*m);
  tactile.update(s, {pressOnPad(*m, at, 2.0)}, 0.001);
  const TactileFrame& f = tactile.arrays()[0].frame();
  EXPECT_NEAR(f.total_force, 2.0, 0.02) << pad;
  EXPECT_NEAR(f.centroid_P.x(), at.x(), 3e-4) << pad;
  EXPECT_NEAR(f.centroid_P.y(), at.y(), 3e-4) << pad;
  EXPECT_EQ(int(f.pressure.size()), f.rows * f.cols);
}

TEST(TactileResolution, CoarseFourByFourConservesAPointLoad) {
  expectPointLoadConserved("rows='4' cols='4' pitch='0.008' spread='0.004'", Vec3(0.002, -0.001, 0));
}

TEST(TactileResolution, FineTwentyEightByTwelveConservesAPointLoad) {
  expectPointLoadConserved("rows='28' cols='12' pitch='0.0017' spread='0.0017'", Vec3(0.0031, 0.0012, 0));
}

}  // namespace
}  // namespace graspsim
