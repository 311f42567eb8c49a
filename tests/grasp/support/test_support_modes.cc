// Support modes that mean the same everywhere (docs/support-poses.md, "Distinct modes" and "The
// stored modes"): poses are compared up to a yaw about the vertical, so a cube has one mode and a
// cuboid three; the committed files are current for the database's geometry; no two stored modes
// of any object are the same pose; and trials on ODE, Bullet and MuJoCo get the same modes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include "core/physics/physics_engine.h"
#include "grasp/campaign/campaign.h"
#include "grasp/campaign/campaign_modes.h"
#include "grasp/campaign/summary_tables.h"
#include "grasp/support/body_points.h"
#include "grasp/support/pose_symmetry.h"
#include "grasp/support/support_modes_file.h"
#include "grasp/support/support_poses.h"
#include "grasp/trial/object_scene.h"
#include "grasp/trial/support_modes.h"
#include "grasp/trial/trial_phases.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
const std::string kAssets = GRASPSIM_ASSET_DIR;

std::vector<Vec3> boxCorners(const Vec3& size) {
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i)
    p.push_back(Vec3((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(), (i & 4 ? 0.5 : -0.5) * size.z()));
  return p;
}

// How many classes the box's six resting poses fall into, up to yaw.
int distinctBoxPoses(const Vec3& size) {
  const std::vector<Vec3> corners = boxCorners(size);
  const std::vector<SupportPose> poses = computeSupportPoses(corners, Vec3::Zero());
  EXPECT_EQ(poses.size(), 6u);
  std::vector<Pose> kept;
  for (const SupportPose& p : poses) {
    bool seen = false;
    for (const Pose& k : kept) seen = seen || samePoseUpToYaw(corners, Vec3::Zero(), k, p.X_WB, 1e-6);
    if (!seen) kept.push_back(p.X_WB);
  }
  return static_cast<int>(kept.size());
}

TEST(PoseSymmetry, CubeHasOnePoseCuboidThreeSquarePrismTwo) {
  EXPECT_EQ(distinctBoxPoses(Vec3(0.05, 0.05, 0.05)), 1);
  EXPECT_EQ(distinctBoxPoses(Vec3(0.11, 0.055, 0.10)), 3);
  EXPECT_EQ(distinctBoxPoses(Vec3(0.04, 0.04, 0.10)), 2);  // standing (either end) and lying (any side)
}

TEST(PoseSymmetry, YawedCopyIsTheSamePoseAMirrorImageOrLiftIsNot) {
  // An irregular tetrahedron-ish point set: no symmetry at all.
  const std::vector<Vec3> pts = {{0, 0, 0}, {0.05, 0, 0}, {0.01, 0.03, 0}, {0.02, 0.01, 0.04}};
  const Vec3 com = (pts[0] + pts[1] + pts[2] + pts[3]) / 4;
  Pose A = Pose::Identity();
  A.translation() = Vec3(-com.x(), -com.y(), 0);
  Pose yawed = Pose::Identity();
  yawed.linear() = Eigen::AngleAxisd(1.234, Vec3::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(samePoseUpToYaw(pts, com, A, yawed * A, 1e-9));
  Pose shifted = A;
  shifted.translation() += Vec3(0.3, -0.2, 0);  // translation in the table plane does not matter
  EXPECT_TRUE(samePoseUpToYaw(pts, com, A, shifted, 1e-9));
  Pose flipped = Pose::Identity();
  flipped.linear() = Eigen::AngleAxisd(kPi, Vec3::UnitX()).toRotationMatrix();  // another face down
  EXPECT_FALSE(samePoseUpToYaw(pts, com, A, flipped * A, 1e-6));
  Pose lifted = A;
  lifted.translation().z() += 1e-3;
  EXPECT_FALSE(samePoseUpToYaw(pts, com, A, lifted, 1e-6));
}

TEST(SupportModeFiles, CommittedFilesAreCurrentForEveryDatabaseAndForeignObject) {
  for (const std::string& name : objectNames(kAssets)) {
    SCOPED_TRACE(name);
    ObjectSource source;
    source.name = name;
    const ObjectScene scene = buildObjectScene(kAssets, source);
    ASSERT_FALSE(scene.support_file.empty());
    const auto stored = readSupportModesFile(scene.support_file);
    ASSERT_TRUE(stored.has_value()) << "run `graspsim support --write`";
    EXPECT_EQ(stored->geometry_key, supportGeometryKey(*scene.model, scene.object_body))
        << "stale: run `graspsim support --write`";
    EXPECT_EQ(stored->object, name);
    EXPECT_EQ(stored->reference_engine, kSupportReferenceEngine);
    ASSERT_FALSE(stored->modes.empty());
    EXPECT_EQ(objectSupportModes(scene).source, SupportModesSource::File);
    // The file round-trips exactly through its one reader and writer.
    EXPECT_EQ(supportModesToJson(supportModesFromJson(supportModesToJson(*stored), "x")), supportModesToJson(*stored));
  }
}

TEST(SupportModeFiles, NoTwoModesOfAnyObjectAreTheSamePoseUpToSymmetry) {
  for (const std::string& name : databaseObjects(kAssets)) {
    SCOPED_TRACE(name);
    ObjectSource source;
    source.name = name;
    const ObjectScene scene = buildObjectScene(kAssets, source);
    const SceneModel& m = *scene.model;
    const std::vector<Vec3> points = bodyHullPoints(m, scene.object_body);
    const Vec3& com = m.bodies[scene.object_body].mass.com;
    double size = 0;
    for (const Vec3& p : points) size = std::max(size, (p - com).norm());
    const std::vector<SupportMode> modes = supportModes(scene);
    for (size_t a = 0; a < modes.size(); ++a) {
      EXPECT_NEAR(objectHeight(m, scene.object_body, modes[a].X_WB), modes[a].height, 1e-12);
      for (size_t b = a + 1; b < modes.size(); ++b)
        EXPECT_FALSE(samePoseUpToYaw(points, com, modes[a].X_WB, modes[b].X_WB, 2e-3 * size)) << "modes " << a << ", " << b;
    }
  }
}

TEST(SupportModeFiles, BallHasOneModeAndNoPaddingBeyondIt) {
  ObjectSource ball;
  ball.name = "ball";
  const ObjectScene scene = buildObjectScene(kAssets, ball);
  EXPECT_EQ(supportModes(scene).size(), 1u);
  try {
    supportModeOrThrow(scene, 1, "--support");
    ADD_FAILURE() << "support 1 of the ball must not exist";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a distinct mode"), std::string::npos) << e.what();
  }
}

TEST(SupportModeFiles, CampaignSkipsSupportIndicesThatAreNotDistinctModesAndSaysSo) {
  CampaignConfig c;
  c.objects = {"ball"};
  c.supports = {0, 1, 2};
  c.cases = {1};
  c.engines = {"ode"};
  const std::vector<PlannedTrial> trials = planTrials(c, kAssets);
  ASSERT_EQ(trials.size(), 1u);  // not padded, not run twice
  EXPECT_EQ(trials[0].config.support, 0);
  const std::vector<SkippedSupport> skipped = skippedSupports(c, kAssets);
  ASSERT_EQ(skipped.size(), 2u);
  EXPECT_EQ(skipped[0].support, 1);
  EXPECT_EQ(skipped[1].support, 2);
  EXPECT_EQ(skipped[0].modes, 1);
  EXPECT_EQ(describeSkipped(skipped), std::vector<std::string>{"ball: support 1, 2 (1 distinct mode)"});
  // summary.md lists them.
  const fs::path dir = fs::temp_directory_path() / ("graspsim_skipped_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  SummaryTables tables = buildSummaryTables({});
  tables.skipped = skipped;
  writeSummaryMarkdown(tables, dir.string());
  std::ifstream in(dir / "summary.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("- ball: support 1, 2 (1 distinct mode): not a distinct mode"), std::string::npos) << md;
  fs::remove_all(dir);
}

TEST(SupportModeFiles, TrialsOnEveryEngineGetTheSameModes) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_modes_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const std::string object : {"mug", "block"}) {
    std::vector<Pose> poses;
    for (const std::string& engine : availableEngines()) {
      TrialConfig cfg;
      cfg.object.name = object;
      cfg.support = 1;
      cfg.engine = engine;
      const TrialSetup setup = setupTrial(cfg, kAssets, dir.string());
      poses.push_back(setup.mode.X_WB);
    }
    ASSERT_GE(poses.size(), 3u) << "ODE, Bullet and MuJoCo";
    for (const Pose& p : poses) EXPECT_EQ(p.matrix(), poses.front().matrix()) << object;  // bit for bit
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace graspsim
