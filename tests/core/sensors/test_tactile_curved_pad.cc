// The curved fingertip pad (core/sensors/pad_surface.h) on synthetic contacts: a contact at arc
// length s lands in the cell whose arc interval holds s, its load along the local normal counts in
// full, depth is measured along that normal, and the pressure centroid lies on the arc with the
// frame's normal the surface normal there.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/sensors/tactile_array.h"
#include "tests/core/sensors/tactile_test_scene.h"

namespace graspsim {
namespace {

constexpr double kRadius = 0.02, kPitch = 0.0034;
constexpr int kRows = 14, kCols = 6;

// The pad bends along x (cylinder axis along y) unless `axis` is "x". The test pad frame is the
// world frame, so the cylinder's centre is at (0, 0, -R).
SceneModelPtr curvedPad(const std::string& extra, const std::string& axis = "y",
                        const std::string& pad = "rows='14' cols='6' pitch='0.0034'") {
  return padScene("tau='0' curvature_radius='0.02' curvature_axis='" + axis + "' " + extra, pad);
}

// The surface point at arc length s along the bending direction (index `bend`), at `height`
// along the outward normal, and that normal.
Vec3 normalAt(double s, int bend) {
  Vec3 n(0, 0, std::cos(s / kRadius));
  n[bend] = std::sin(s / kRadius);
  return n;
}
Vec3 onArc(double s, double across, int bend, double height = 0) {
  Vec3 p = Vec3(0, 0, -kRadius) + (kRadius + height) * normalAt(s, bend);
  p[1 - bend] = across;
  return p;
}

const TactileFrame& pressOnce(TactileSystem& tactile, const SceneModel& m, const Contact& c) {
  tactile.update(makeInitialState(m), {c}, 0.001);
  return tactile.arrays()[0].frame();
}

TEST(CurvedPad, ContactAtArcLengthLandsInItsCell) {
  auto m = curvedPad("spread='0'");
  TactileSystem tactile(*m);
  const double s = (9 - (kRows - 1) / 2.0) * kPitch + 0.3 * kPitch;  // in row 9's arc interval
  const double y = (1 - (kCols - 1) / 2.0) * kPitch - 0.2 * kPitch;  // in column 1
  const TactileFrame& f = pressOnce(tactile, *m, pressOnPad(*m, onArc(s, y, 0), 2.0, normalAt(s, 0)));
  const int hit = int(std::max_element(f.pressure.begin(), f.pressure.end()) - f.pressure.begin());
  EXPECT_EQ(hit, 9 * kCols + 1);
  // The load presses along the local normal (27 degrees from the pad's z here): all of it counts.
  EXPECT_NEAR(f.total_force, 2.0, 1e-9);
}

TEST(CurvedPad, BendingAlongYMapsColumnsByArcLength) {
  auto m = curvedPad("spread='0'", "x", "rows='6' cols='14' pitch='0.0034'");
  TactileSystem tactile(*m);
  const double s = (12 - 6.5) * kPitch + 0.3 * kPitch;  // column 12 of 14 (its chord would say 11)
  const TactileFrame& f = pressOnce(tactile, *m, pressOnPad(*m, onArc(s, 0.004, 1), 1.0, normalAt(s, 1)));
  const int hit = int(std::max_element(f.pressure.begin(), f.pressure.end()) - f.pressure.begin());
  EXPECT_EQ(hit, 4 * 14 + 12);  // x = 0.004 is in row 4 of 6 (centres at (i - 2.5) * pitch)
}

TEST(CurvedPad, DepthIsMeasuredAlongTheLocalNormal) {
  auto m = curvedPad("depth='0.004' spread='0'");
  const double s = 0.018;  // ~52 degrees round the arc: a flat pad's z would misjudge the depth
  TactileSystem inside(*m), beyond(*m);
  EXPECT_NEAR(pressOnce(inside, *m, pressOnPad(*m, onArc(s, 0, 0, -0.003), 1.0, normalAt(s, 0))).total_force, 1.0, 0.02);
  EXPECT_EQ(pressOnce(beyond, *m, pressOnPad(*m, onArc(s, 0, 0, -0.005), 1.0, normalAt(s, 0))).total_force, 0.0);
}

TEST(CurvedPad, CentroidLiesOnTheArcAndTheNormalIsTheSurfaceNormalThere) {
  auto m = curvedPad("");  // the default spread blurs the load over several cells
  TactileSystem tactile(*m);
  const double s = 0.0083, y = -0.0021;
  const TactileFrame& f = pressOnce(tactile, *m, pressOnPad(*m, onArc(s, y, 0), 2.0, normalAt(s, 0)));
  const Vec3 from_axis(f.centroid_P.x(), 0, f.centroid_P.z() + kRadius);
  EXPECT_NEAR(from_axis.norm(), kRadius, 1e-12) << "centroid off the arc";
  const double s_centroid = kRadius * std::atan2(from_axis.x(), from_axis.z());
  EXPECT_NEAR(s_centroid, s, 3e-4);
  EXPECT_NEAR(f.centroid_P.y(), y, 3e-4);
  EXPECT_NEAR((f.normal_W - from_axis / kRadius).norm(), 0.0, 1e-12);  // pad frame = world here
  EXPECT_NEAR((f.centroid_W - f.centroid_P).norm(), 0.0, 1e-15);
  EXPECT_NEAR(f.total_force, 2.0, 0.02);
}

TEST(CurvedPad, ALoadOnAFlatPadAtTheSameSpotCountsOnlyItsNormalPart) {
  // The contrast that makes the curved mapping matter: the flat pad projects the same contact's
  // force on its one normal, though the point, 3.5 mm below its plane, still counts.
  auto flat = padScene("tau='0' depth='0.008'");
  const double s = 0.012;
  TactileSystem tactile(*flat);
  const TactileFrame& f = pressOnce(tactile, *flat, pressOnPad(*flat, onArc(s, 0, 0), 2.0, normalAt(s, 0)));
  EXPECT_NEAR(f.total_force, 2.0 * std::cos(s / kRadius), 0.02);
}

// What the curved mapping costs per update (printed for the report; the bound only catches an
// order-of-magnitude regression): 12 contacts on one 14 x 6 pad, curved against flat.
TEST(CurvedPad, MappingCostPerUpdate) {
  auto time_per_update = [](const SceneModel& m, bool curved) {
    ContactList c;
    for (int k = 0; k < 12; ++k) {
      const double s = -0.015 + 0.0027 * k;
      c.push_back(pressOnPad(m, curved ? onArc(s, 0.001 * (k % 5 - 2), 0) : Vec3(s, 0.001 * (k % 5 - 2), 0), 0.5,
                             curved ? normalAt(s, 0) : Vec3::UnitZ()));
    }
    TactileSystem tactile(m);
    const SimState st = makeInitialState(m);
    const int n = 2000;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) tactile.update(st, c, 0.001);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n;
  };
  const double flat = time_per_update(*padScene("tau='0'"), false), curved = time_per_update(*curvedPad(""), true);
  std::printf("tactile update, 12 contacts on a 14x6 pad: flat %.2f us, curved %.2f us\n", flat * 1e6, curved * 1e6);
  EXPECT_LT(curved, 3 * flat + 20e-6);
}

TEST(CurvedPad, SceneRejectsAnArcBeyondHalfTheCylinder) {
  try {
    padScene("curvature_radius='0.01'");  // 14 x 3.4 mm = 47.6 mm of arc > pi x 10 mm
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("curvature_radius"), std::string::npos) << e.what();
  }
}

TEST(TactileVariantAttributes, OutOfRangeValuesAreNamed) {
  for (const char* bad : {"noise='-1'", "offset='nan'", "dead_fraction='1.5'", "bits='30'", "threshold='-2'",
                          "threshold='300000'", "curvature_radius='-0.01'", "curvature_axis='z'"}) {
    const std::string field = std::string(bad).substr(0, std::string(bad).find('='));
    try {
      padScene(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << bad << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace graspsim
