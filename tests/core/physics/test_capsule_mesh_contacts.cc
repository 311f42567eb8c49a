// Capsule-mesh contacts agree with the geometry: a capsule clear of a mesh gets no contact from it,
// and one that touches it gets no point deeper than it really overlaps a triangle (its axis'
// distance to the triangle short of the radius). The cases are real: the thumb's distal link
// (capsule r 14 mm) at the legs of CGAL's cow in the ODE trial that ended in simulation_failure
// ("body 'object' penetrates 'sdh_thumb_distal' by 0.0205 m"; cow_legs_patch.h). There ODE's
// capsule collider with concave-edge flags reported 20 points up to 20 mm deep on this patch with
// the capsule 1.1 mm clear, and 18.5 mm where it overlaps by 1.2 mm. MuJoCo is left out: it
// collides a mesh as convex pieces, and the hull of this open, folded patch does reach the capsule.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "core/mesh/triangle_distance.h"
#include "tests/core/physics/cow_legs_patch.h"
#include "tests/core/physics/engine_rig.h"

namespace graspsim {
namespace {

using test::CowThumbPoses;
using test::EngineRig;

// The thumb's distal capsule, 27.25 mm along the link's z from its frame (assets/robots/sdh.xml).
constexpr double kCapsuleRadius = 0.014, kCapsuleLength = 0.0545, kCapsuleOffset = 0.02725;  // [m]

std::string poseAttributes(const Vec3& p, const Eigen::Quaterniond& q) {
  const Vec3 rpy = rpyFromRotation(q.normalized().toRotationMatrix());
  char s[200];
  std::snprintf(s, sizeof s, R"(pos="%.17g %.17g %.17g" rpy="%.17g %.17g %.17g")", p.x(), p.y(), p.z(), rpy.x(), rpy.y(),
                rpy.z());
  return s;
}

// The patch as a weightless rigid body (a box placeholder whose shape becomes the patch) and the
// capsule as a kinematic body, at the recorded poses.
SceneModelPtr capsuleAtCowLegs(const CowThumbPoses& at) {
  char capsule[200];
  std::snprintf(capsule, sizeof capsule, R"(<geom type="capsule" radius="%g" length="%g" pos="0 0 %g"/>)",
                kCapsuleRadius, kCapsuleLength, kCapsuleOffset);
  const std::string xml = test::scene(
      std::string(test::kNoGravity) + "<body name=\"cow\" kind=\"rigid\" " +
      poseAttributes(at.cow_position, at.cow_rotation) +
      R"(><inertial mass="0.1" inertia="1e-4 1e-4 1e-4"/><geom type="box" size="0.01 0.01 0.01"/></body>)" +
      "<body name=\"thumb\" kind=\"kinematic\" " + poseAttributes(at.thumb_position, at.thumb_rotation) + ">" +
      capsule + "</body>");
  auto model = std::make_shared<SceneModel>(*loadSceneString(xml, "<test>", test::kObjects));
  auto patch = std::make_shared<TriMesh>();
  patch->vertices = test::kCowLegsVertices;
  patch->triangles = test::kCowLegsTriangles;
  MeshShape shape;
  shape.mesh = patch;
  shape.source = "cow.off (legs)";
  model->bodies[model->body("cow")].geometries[0].shape = shape;
  return model;
}

// The capsule's axis' distance to the nearest triangle of the patch [m].
double axisDistanceToPatch(const CowThumbPoses& at) {
  const Pose X_WT = makePose(at.thumb_position, at.thumb_rotation.normalized().toRotationMatrix());
  const Pose X_WC = makePose(at.cow_position, at.cow_rotation.normalized().toRotationMatrix());
  const Vec3 centre = X_WT * Vec3(0, 0, kCapsuleOffset), half = 0.5 * kCapsuleLength * X_WT.linear().col(2);
  const auto& v = test::kCowLegsVertices;
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& t : test::kCowLegsTriangles)
    nearest = std::min(nearest, segmentTriangleDistance(centre - half, centre + half, X_WC * v[t[0]], X_WC * v[t[1]],
                                                        X_WC * v[t[2]]));
  return nearest;
}

struct Touch {
  size_t points = 0;
  double deepest = 0;  // [m]
};

Touch contactsAfterOneStep(const std::string& engine, const CowThumbPoses& at) {
  EngineRig rig(engine, capsuleAtCowLegs(at), PhysicsConfig{});
  rig.step();
  Touch out;
  for (const Contact& c : rig.contacts()) {
    ++out.points;
    out.deepest = std::max(out.deepest, c.depth);
  }
  return out;
}

class CapsuleAtMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(CapsuleAtMesh, ClearOfTheMeshTouchesNothing) {
  const double clearance = axisDistanceToPatch(test::kCapsuleClearOfTheLegs) - kCapsuleRadius;
  ASSERT_GT(clearance, 0.001) << "the case must keep the capsule clear of the patch";
  const Touch touch = contactsAfterOneStep(GetParam(), test::kCapsuleClearOfTheLegs);
  EXPECT_EQ(touch.points, 0u) << "deepest " << touch.deepest << " m, with the capsule " << clearance << " m clear";
}

TEST_P(CapsuleAtMesh, TouchingTheMeshIsNoDeeperThanTheOverlap) {
  const double overlap = kCapsuleRadius - axisDistanceToPatch(test::kCapsuleTouchingTheLegs);
  ASSERT_GT(overlap, 0.001) << "the case must have the capsule in the patch";
  const Touch touch = contactsAfterOneStep(GetParam(), test::kCapsuleTouchingTheLegs);
  EXPECT_GT(touch.points, 0u);
  // A point's depth along its normal is at least the overlap (the shortest way out) and, on a
  // surface this gently curved, hardly more.
  EXPECT_LT(touch.deepest, overlap + 0.0005) << "overlap " << overlap << " m";
}

std::vector<std::string> enginesWithSurfaceMeshes() {
  std::vector<std::string> out;
  for (const std::string& e : availableEngines())
    if (e != "mujoco") out.push_back(e);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Engines, CapsuleAtMesh, ::testing::ValuesIn(enginesWithSurfaceMeshes()),
                         [](const auto& info) { return info.param; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CapsuleAtMesh);

}  // namespace
}  // namespace graspsim
