// Exact segment and triangle distances against the geometry's definition: the smallest distance
// between densely sampled points of both (which can only be larger, by at most the sampling step),
// and cases whose answer is known in closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/mesh/triangle_distance.h"

namespace graspsim {
namespace {

constexpr int kSegmentSamples = 200;
constexpr int kTriangleSamples = 80;  // per barycentric direction

// min over sampled segment points s and triangle points t of |s - t|.
double sampledSegmentTriangleDistance(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, const Vec3& c) {
  std::vector<Vec3> triangle;
  for (int i = 0; i <= kTriangleSamples; ++i)
    for (int j = 0; i + j <= kTriangleSamples; ++j)
      triangle.push_back(a + (b - a) * (double(i) / kTriangleSamples) + (c - a) * (double(j) / kTriangleSamples));
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= kSegmentSamples; ++k) {
    const Vec3 s = p0 + (p1 - p0) * (double(k) / kSegmentSamples);
    for (const Vec3& t : triangle) best = std::min(best, (s - t).norm());
  }
  return best;
}

// The sampling's worst error: half the larger of its steps along the segment and the triangle.
double samplingError(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, const Vec3& c) {
  const double edge = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
  return (p1 - p0).norm() / kSegmentSamples + 2 * edge / kTriangleSamples;
}

TEST(TriangleDistance, SegmentTriangleMatchesDenseSamplingOnRandomCases) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  auto point = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  int separated = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Vec3 a = point(), b = point(), c = point(), p0 = point(), p1 = point();
    const double exact = segmentTriangleDistance(p0, p1, a, b, c);
    const double sampled = sampledSegmentTriangleDistance(p0, p1, a, b, c);
    EXPECT_LE(exact, sampled + 1e-12) << "trial " << trial;  // no sampled pair is closer than the exact one
    EXPECT_GE(exact, sampled - samplingError(p0, p1, a, b, c)) << "trial " << trial;
    if (exact > 0) ++separated;
  }
  EXPECT_GT(separated, 30);  // most random pairs are apart: the cases exercise more than piercing
}

TEST(TriangleDistance, KnownCases) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  // Piercing the face, touching it with an end, lying in its plane across it: 0.
  EXPECT_EQ(segmentTriangleDistance(Vec3(0.2, 0.2, -1), Vec3(0.2, 0.2, 1), a, b, c), 0);
  EXPECT_NEAR(segmentTriangleDistance(Vec3(0.2, 0.2, 0), Vec3(0.2, 0.2, 1), a, b, c), 0, 1e-15);
  EXPECT_NEAR(segmentTriangleDistance(Vec3(-1, 0.3, 0), Vec3(2, 0.3, 0), a, b, c), 0, 1e-15);
  // Parallel to the face above it: its height; a vertical segment beside the hypotenuse: the
  // distance of its foot to that edge; the segment's end nearest a vertex.
  EXPECT_NEAR(segmentTriangleDistance(Vec3(0.1, 0.1, 0.3), Vec3(0.3, 0.2, 0.3), a, b, c), 0.3, 1e-15);
  EXPECT_NEAR(segmentTriangleDistance(Vec3(1, 1, -1), Vec3(1, 1, 1), a, b, c), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(segmentTriangleDistance(Vec3(-0.3, -0.4, 0), Vec3(-3, -4, 0), a, b, c), 0.5, 1e-15);
  // A ray through the face from either side, one missing it, one parallel to it.
  EXPECT_NEAR(rayTriangleHit(Vec3(0.2, 0.2, 2), Vec3(0, 0, -0.5), a, b, c), 4, 1e-15);
  EXPECT_NEAR(rayTriangleHit(Vec3(0.2, 0.2, -1), Vec3(0, 0, 1), a, b, c), 1, 1e-15);
  EXPECT_EQ(rayTriangleHit(Vec3(0.8, 0.8, 1), Vec3(0, 0, -1), a, b, c), std::numeric_limits<double>::infinity());
  EXPECT_EQ(rayTriangleHit(Vec3(0.2, 0.2, 1), Vec3(1, 0, 0), a, b, c), std::numeric_limits<double>::infinity());
  // Segments: crossing (0), skew lines 0.25 apart, parallel, a point.
  EXPECT_NEAR(segmentSegmentDistance(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 1, 0)), 0, 1e-15);
  EXPECT_NEAR(segmentSegmentDistance(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 0.25), Vec3(0, 1, 0.25)), 0.25, 1e-15);
  EXPECT_NEAR(segmentSegmentDistance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0.5, 0), Vec3(3, 0.5, 0)), std::hypot(1, 0.5), 1e-15);
  EXPECT_NEAR(segmentSegmentDistance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 2, 0), Vec3(0.5, 2, 0)), 2, 1e-15);
}

TEST(TriangleDistance, ClosestPointOnTriangleIsOnItAndNoSampleIsCloser) {
  const Vec3 a(0.01, -0.02, 0.03), b(0.04, 0.01, -0.01), c(-0.03, 0.02, 0.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  for (int trial = 0; trial < 40; ++trial) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const Vec3 q = closestPointOnTriangle(p, a, b, c);
    EXPECT_NEAR((q - a).cross(b - a).dot(c - a), 0, 1e-15);  // in the triangle's plane
    EXPECT_LE((q - p).norm(), sampledSegmentTriangleDistance(p, p, a, b, c) + 1e-12);
  }
}

}  // namespace
}  // namespace graspsim
