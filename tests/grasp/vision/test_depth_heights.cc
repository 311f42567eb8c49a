// Height from depth (docs/approach-objective.md, "Heights"): the object's top measured in the
// overhead camera's depth image against the true top of its mesh in the pose; the blind limits
// computed from the database; and the depth mode planning tall objects the blind mode cannot, with
// eq. 1's height term then choosing among touch heights.
#include <gtest/gtest.h>

#include "core/collision/collision_world.h"
#include "core/kinematics/forward.h"
#include "core/kinematics/ik.h"
#include "grasp/trial/database_heights.h"
#include "grasp/trial/object_scene.h"
#include "grasp/trial/perception.h"
#include "grasp/trial/support_modes.h"
#include "render/render_scene.h"
#include "render/renderer.h"

namespace graspsim {
namespace {

const std::string kAssets = GRASPSIM_ASSET_DIR;

ObjectScene sceneOf(const std::string& name) {
  ObjectSource source;
  source.name = name;
  return buildObjectScene(kAssets, source);
}

// The tallest of the object's three most probable support modes (a full-size object standing up).
SupportMode tallestMode(const ObjectScene& scene) {
  const auto modes = supportModes(scene);
  return *std::max_element(modes.begin(), modes.end(),
                           [](const SupportMode& a, const SupportMode& b) { return a.height < b.height; });
}

// A scene's object in pose X, as the camera sees it.
struct Seen {
  SimState state;
  Perception perception;
};
Seen look(const ObjectScene& scene, const Pose& X) {
  const SceneModel& m = *scene.model;
  Seen out{makeInitialState(m), {}};
  setFloatingPose(m, out.state, m.bodies[scene.object_body].frame, X);
  render::Renderer renderer;
  const render::RenderModel rmodel(m);
  out.perception = perceive(renderer, rmodel, m, out.state, scene.object_body);
  return out;
}

TEST(DepthHeights, MeasuredTopMatchesTheTrueTopOnAndOffTheOpticalAxis) {
  struct Case {
    std::string object;
    bool tallest;     // the tallest support mode, else the most probable
    Vec3 shift;       // [m] away from the table centre (and the camera's nadir)
    double yaw;       // [rad]
  };
  const std::vector<Case> cases = {{"block", false, Vec3::Zero(), 0.0},
                                   {"banana", false, Vec3::Zero(), 0.0},
                                   {"bottle_tall", true, Vec3::Zero(), 0.0},
                                   {"cereal_box_tall", true, Vec3(0.06, 0.04, 0), 0.4},
                                   {"snack_can", true, Vec3(0.12, -0.09, 0), 0.0},
                                   {"spray_bottle_tall", true, Vec3(-0.10, 0.05, 0), 1.0}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.object);
    const ObjectScene scene = sceneOf(c.object);
    const auto modes = supportModes(scene);
    Pose X = c.tallest ? tallestMode(scene).X_WB : modes.front().X_WB;
    X = makePose(c.shift) * Pose(Eigen::AngleAxisd(c.yaw, Vec3::UnitZ())) * X;
    const double truth = objectHeight(*scene.model, scene.object_body, X);
    const Seen seen = look(scene, X);
    ASSERT_TRUE(seen.perception.blob.found) << seen.perception.blob.problem;
    const MeasuredHeights& h = seen.perception.heights;
    EXPECT_GT(h.pixels, 100);
    EXPECT_NEAR(h.top, truth, 0.003) << "true top " << truth << " m";
  }
}

TEST(DepthHeights, BlindLimitsAreTheDatabaseSetsExtremeTops) {
  const DatabaseHeights paper = databaseHeights(kAssets, "paper");
  const DatabaseHeights full = databaseHeights(kAssets, "full_size");
  // Paper objects are squashed to 10 cm as generated and no longer than that (the cereal box is
  // 9.5 cm long), so no resting pose is taller: above 0.10 m the SDH reaches no touch height.
  EXPECT_DOUBLE_EQ(paper.zmax, 0.10) << paper.highest;
  EXPECT_GT(paper.zmin, PlannerConfig{}.h_touch) << "the blind touch height stays below every paper object";
  EXPECT_LT(paper.zmin, 0.05) << paper.lowest;
  EXPECT_DOUBLE_EQ(full.zmax, 0.25) << full.highest;  // the 1 l bottle and the cereal box standing
  EXPECT_GT(full.zmin, paper.zmin);
  PlannerConfig given;
  given.zmax = 0.12;
  resolveDatabaseHeights(given, kAssets, "paper");
  EXPECT_EQ(given.zmax, 0.12) << "a configured limit is kept";
  EXPECT_EQ(given.zmin, paper.zmin);
}

TEST(DepthHeights, HeightsFromAnotherProcessAreUsedBitForBitAndCheckedWhenRead) {
  // What a campaign writes into manifest.json and its trial workers read back.
  const DatabaseHeights paper = databaseHeights(kAssets, "paper");
  const nlohmann::json text = nlohmann::json::parse(databaseHeightsToJson(paper).dump());
  const DatabaseHeights back = databaseHeightsFromJson(text, FieldPath("manifest.json", "database_heights.paper"));
  EXPECT_EQ(back.zmin, paper.zmin);  // exactly: the workers plan with the parent's bits
  EXPECT_EQ(back.zmax, paper.zmax);
  EXPECT_EQ(back.lowest, paper.lowest);
  EXPECT_EQ(back.highest, paper.highest);
  // Remembered heights are answered without reading the database (this directory does not exist).
  const std::string nowhere = "/nonexistent/graspsim-assets";
  EXPECT_THROW(databaseHeights(nowhere, "paper"), std::exception);
  rememberDatabaseHeights(nowhere, "paper", back);
  EXPECT_EQ(databaseHeights(nowhere, "paper").zmax, paper.zmax);
  // A damaged entry names its field.
  nlohmann::json bad = text;
  bad["zmax"] = "tall";
  try {
    databaseHeightsFromJson(bad, FieldPath("manifest.json", "database_heights.paper"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("database_heights.paper.zmax"), std::string::npos) << e.what();
  }
  bad = text;
  bad["zmin"] = 0.5;
  EXPECT_THROW(databaseHeightsFromJson(bad, FieldPath("manifest.json", "database_heights.paper")), InputError);
}

// The robot at the chosen approach's grasp pose (arm IK solution, hand in its pre-shape) touches
// nothing of the real object.
bool graspPoseIsFreeOfTheObject(const ObjectScene& scene, SimState s, const PlannerConfig& config, const Approach& a) {
  const SceneModel& m = *scene.model;
  const HandModel hand(scene.model, HandNames{}, config.closing);
  setDeviceDofs(m, s, m.device(config.arm_device), Eigen::Map<const VecX>(a.arm_q.data(), 7));
  hand.setHandJoints(s, a.phi, std::vector<double>(hand.numFingers(), 0.0));
  forwardKinematics(m, s);
  CollisionWorld world(scene.model);
  world.update(s);
  BodySet robot = BodySet::ofDevice(m, hand.device());
  robot.add(BodySet::ofDevice(m, config.arm_device));
  return !world.inCollision(robot, BodySet::ofBody(scene.object_body));
}

TEST(DepthHeights, DepthModePlansATallObjectTheBlindModeCannot) {
  const ObjectScene scene = sceneOf("snack_can");
  const SupportMode standing = tallestMode(scene);
  ASSERT_GT(standing.height, 0.15);
  const Seen seen = look(scene, standing.X_WB);
  PlannerConfig blind;
  blind.global_samples = 1000;
  blind.max_verified = 60;
  resolveDatabaseHeights(blind, kAssets, "full_size");
  const PlanResult none = ApproachPlanner(scene.model, blind).plan(seen.perception.blob.contour,
                                                                   seen.perception.camera.X_WC.translation());
  EXPECT_FALSE(none.found()) << "blind: the fingers must touch below zmin under a 25 cm volume";
  EXPECT_EQ(none.rejected_collision, none.verified);

  PlannerConfig depth = blind;
  depth.height_source = HeightSource::Depth;
  const PlanResult plan = ApproachPlanner(scene.model, depth).plan(
      seen.perception.blob.contour, seen.perception.camera.X_WC.translation(), &seen.perception.heights);
  ASSERT_TRUE(plan.found());
  const Approach& a = plan.chosen();
  EXPECT_NEAR(plan.heights.zmax, standing.height + depth.top_clearance, 0.003);
  EXPECT_GE(a.h, plan.heights.touch_low);
  EXPECT_LE(a.h, plan.heights.touch_high);
  EXPECT_GT(a.h, 0.15) << "the fingers touch near the top of the 23 cm can";
  EXPECT_TRUE(graspPoseIsFreeOfTheObject(scene, seen.state, depth, a));
}

// Eq. 1's a1 (h - zmax): with a touch band it picks the touch height; blind, h is fixed, so a1
// shifts every score by the same amount and the chosen approach does not change.
TEST(DepthHeights, HeightWeightA1ChoosesTheTouchHeightOnlyWhenThereIsABand) {
  const ObjectScene tall = sceneOf("snack_can");
  const Seen seen = look(tall, tallestMode(tall).X_WB);
  auto chosen = [&](const ObjectScene& scene, const Seen& s, PlannerConfig c, double a1) {
    c.a1 = a1;
    const PlanResult plan = ApproachPlanner(scene.model, c).plan(s.perception.blob.contour,
                                                                 s.perception.camera.X_WC.translation(), &s.perception.heights);
    EXPECT_TRUE(plan.found()) << "a1 " << a1;
    return plan.found() ? plan.chosen() : Approach{};
  };
  PlannerConfig depth;
  depth.global_samples = 1000;
  depth.height_source = HeightSource::Depth;
  const Approach low = chosen(tall, seen, depth, 1.0), high = chosen(tall, seen, depth, -1.0);
  EXPECT_LT(low.h + 0.03, high.h) << "a1 > 0 prefers touching low, a1 < 0 high";

  const ObjectScene block = sceneOf("block");
  const Seen block_seen = look(block, supportModes(block).front().X_WB);
  PlannerConfig blind;
  blind.global_samples = 1000;
  resolveDatabaseHeights(blind, kAssets, "paper");
  const Approach off = chosen(block, block_seen, blind, 0.0), on = chosen(block, block_seen, blind, 1.0);
  EXPECT_EQ(off.x, on.x);
  EXPECT_EQ(off.y, on.y);
  EXPECT_EQ(off.theta, on.theta);
  EXPECT_EQ(off.phi, on.phi);
  EXPECT_EQ(off.h, on.h);
  EXPECT_NEAR(on.score - off.score, blind.h_touch - blind.zmax, 1e-12);
}

}  // namespace
}  // namespace graspsim
