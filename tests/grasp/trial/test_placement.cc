// Object placements (docs/placements.md): drawn deterministically per (seed, object, index), inside
// the region, and never off the table, out of the camera's image or touching the robot.
#include <gtest/gtest.h>

#include <set>

#include "core/common/error.h"
#include "core/kinematics/forward.h"
#include "core/kinematics/ik.h"
#include "grasp/support/body_points.h"
#include "grasp/trial/database_heights.h"
#include "grasp/trial/placement.h"
#include "grasp/trial/trial_phases.h"

namespace graspsim {
namespace {

// The scene of a database object with the robot at home and the object in support mode 0
// (without settling: these checks are geometric).
struct PlacedObject {
  ObjectScene scene;
  SimState home;
  Pose X_centre;
};

PlacedObject databaseObjectAtHome(const std::string& name) {
  TrialConfig cfg;
  cfg.object.name = name;
  ObjectScene scene = buildObjectScene(GRASPSIM_ASSET_DIR, cfg.object);
  const SceneModel& m = *scene.model;
  const Pose X_centre = supportModes(scene).front().X_WB;
  SimState home = makeInitialState(m);
  const VecX arm_home = Eigen::Map<const VecX>(cfg.planner.arm_home.data(), 7);
  setDeviceDofs(m, home, m.device(cfg.planner.arm_device), arm_home);
  setFloatingPose(m, home, m.bodies[scene.object_body].frame, X_centre);
  forwardKinematics(m, home);
  return {std::move(scene), home, X_centre};
}

TEST(Placement, SameSeedObjectAndIndexGiveTheSamePlacementBitForBit) {
  const PlacedObject o = databaseObjectAtHome("block");
  const PlacementCheck check(o.scene.model, o.scene.object_body, o.home);
  PlacementSampling sampling;
  sampling.count = 4;
  std::set<double> xs;
  for (int index = 1; index < 4; ++index) {
    const ObjectPlacement a = samplePlacement(sampling, 7, "block", index, o.X_centre, check);
    const ObjectPlacement b = samplePlacement(sampling, 7, "block", index, o.X_centre, check);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.yaw, b.yaw);
    EXPECT_EQ(a.index, index);
    xs.insert(a.x);
    // Another seed or another object name draws another placement.
    EXPECT_NE(samplePlacement(sampling, 8, "block", index, o.X_centre, check).x, a.x);
    EXPECT_NE(samplePlacement(sampling, 7, "block2", index, o.X_centre, check).x, a.x);
  }
  EXPECT_EQ(xs.size(), 3u) << "each index draws its own placement";
  const ObjectPlacement first = samplePlacement(sampling, 7, "block", 0, o.X_centre, check);
  EXPECT_EQ(first.x, 0.0);
  EXPECT_EQ(first.y, 0.0);
  EXPECT_EQ(first.yaw, 0.0);
}

TEST(Placement, DrawsStayInTheRegionAndPassEveryCheck) {
  const PlacedObject o = databaseObjectAtHome("cereal_box");
  const PlacementCheck check(o.scene.model, o.scene.object_body, o.home);
  PlacementSampling sampling;
  sampling.count = 30;
  sampling.yaw_min = -0.5;
  sampling.yaw_max = 1.0;
  for (int index = 1; index < sampling.count; ++index) {
    const ObjectPlacement p = samplePlacement(sampling, 1, "cereal_box", index, o.X_centre, check);
    EXPECT_GE(p.x, sampling.x_min);
    EXPECT_LE(p.x, sampling.x_max);
    EXPECT_GE(p.y, sampling.y_min);
    EXPECT_LE(p.y, sampling.y_max);
    EXPECT_GE(p.yaw, sampling.yaw_min);
    EXPECT_LE(p.yaw, sampling.yaw_max);
    EXPECT_EQ(check.problem(placedPose(p, o.X_centre)), "");
  }
}

TEST(Placement, PlacedPoseMovesTheCentreOfMassAndTurnsAboutTheVertical) {
  const PlacedObject o = databaseObjectAtHome("banana");
  const SceneModel& m = *o.scene.model;
  const Vec3 com_B = m.bodies[o.scene.object_body].mass.com;
  const ObjectPlacement p{0.05, -0.08, 0.7, 1};
  const Pose X = placedPose(p, o.X_centre);
  const Vec3 before = o.X_centre * com_B, after = X * com_B;
  EXPECT_NEAR(after.x() - before.x(), 0.05, 1e-6) << "the support pose puts the centre of mass above the origin";
  EXPECT_NEAR(after.y() - before.y(), -0.08, 1e-6);
  EXPECT_NEAR(after.z(), before.z(), 1e-12);
  const Vec3 up = X.linear() * o.X_centre.linear().transpose() * Vec3::UnitZ();
  EXPECT_NEAR(up.z(), 1.0, 1e-12) << "a turn about the vertical only";
}

TEST(Placement, OffTheTableOrOutOfTheImageIsRefused) {
  const PlacedObject o = databaseObjectAtHome("bottle");
  const PlacementCheck check(o.scene.model, o.scene.object_body, o.home);
  EXPECT_EQ(check.problem(o.X_centre), "");
  // The table top is 0.7 m square about the centre; the image sees y within about +-0.3 m.
  EXPECT_EQ(check.problem(placedPose({0.34, 0, 0, 0}, o.X_centre)), "part of the object is off the table top");
  EXPECT_EQ(check.problem(placedPose({0, 0.30, 0, 0}, o.X_centre)), "part of the object is outside the camera's image");
  // Towards the arm's pedestal it is off the table first.
  EXPECT_EQ(check.problem(placedPose({-0.5, 0, 0, 0}, o.X_centre)), "part of the object is off the table top");
}

TEST(Placement, ObjectTouchingTheHandIsRefused) {
  const PlacedObject o = databaseObjectAtHome("block");
  const SceneModel& m = *o.scene.model;
  // The hand palm-down over (0.02, 0, 0.12) by IK, instead of the arm's home out of view.
  const TrialConfig cfg;
  const HandModel hand(o.scene.model);
  const int arm = m.device(cfg.planner.arm_device);
  const int flange = m.frame(cfg.planner.arm_flange);
  SimState reaching = o.home;
  const Pose X_flange_palm = reaching.X_WF[flange].inverse() * reaching.X_WF[hand.palmFrame()];
  const IkResult ik = solveIk(m, reaching, arm, flange, HandModel::handDownPose(0.02, 0, 0.12, 0) * X_flange_palm.inverse(),
                              deviceDofs(m, reaching, arm));
  ASSERT_TRUE(ik.success) << ik.failure;
  setDeviceDofs(m, reaching, arm, ik.q);
  forwardKinematics(m, reaching);
  const PlacementCheck check(o.scene.model, o.scene.object_body, reaching);
  // Raised towards the hand, the block meets it before it leaves the camera's image.
  std::string problem;
  for (double dz = 0; dz < 0.2 && problem.empty(); dz += 0.005) {
    Pose X = placedPose({0.02, 0, 0, 0}, o.X_centre);
    X.translation().z() += dz;
    problem = check.problem(X);
  }
  EXPECT_EQ(problem, "the object touches something other than the table");
}

// A 7 x 5 cm box contour centred at (x, y), turned by yaw.
Contour2D boxContour(double x, double y, double yaw) {
  Contour2D c;
  const Eigen::Rotation2Dd R(yaw);
  for (const Vec2& d : {Vec2(-0.035, -0.025), Vec2(0.035, -0.025), Vec2(0.035, 0.025), Vec2(-0.035, 0.025)})
    c.points.push_back(Vec2(x, y) + R * d);
  return c;
}

bool planFound(const ApproachPlanner& planner, double x, double y, double yaw) {
  return planner.plan(boxContour(x, y, yaw), Vec3(0, 0, 1.0)).found();
}

TEST(Placement, DefaultRegionCornersAreReachableAndInView) {
  const PlacedObject o = databaseObjectAtHome("block");
  PlannerConfig config;
  config.global_samples = 800;
  config.max_verified = 120;
  resolveDatabaseHeights(config, GRASPSIM_ASSET_DIR, "paper");  // blind limits, as a trial of the block has
  const ApproachPlanner planner(o.scene.model, config);
  for (double x : {kPlacementXMin, kPlacementXMax})
    for (double y : {kPlacementYMin, kPlacementYMax})
      for (double yaw : {0.0, kPi / 4, kPi / 2}) EXPECT_TRUE(planFound(planner, x, y, yaw)) << x << ", " << y << ", yaw " << yaw;
  // The region's corners with an object on them are in the camera's image.
  const PlacementCheck check(o.scene.model, o.scene.object_body, o.home);
  for (double x : {kPlacementXMin, kPlacementXMax})
    for (double y : {kPlacementYMin, kPlacementYMax}) EXPECT_EQ(check.problem(placedPose({x, y, 0.3, 0}, o.X_centre)), "");
}

TEST(Placement, BadRegionsAreNamed) {
  PlacementSampling s;
  s.x_min = 0.2;
  s.x_max = 0.1;
  EXPECT_THROW(s.validate(), InputError);
  s = PlacementSampling{};
  s.count = 0;
  EXPECT_THROW(s.validate(), InputError);
  s = PlacementSampling{};
  s.yaw_min = -4;
  s.yaw_max = 4;
  EXPECT_THROW(s.validate(), InputError);
}

TEST(Placement, ARegionWithNoRoomForTheObjectIsAnInputError) {
  const PlacedObject o = databaseObjectAtHome("block");
  const PlacementCheck check(o.scene.model, o.scene.object_body, o.home);
  PlacementSampling s;
  s.count = 2;
  s.x_min = s.x_max = 0.5;  // beyond the table's edge
  EXPECT_THROW(samplePlacement(s, 1, "block", 1, o.X_centre, check), InputError);
}

}  // namespace
}  // namespace graspsim
