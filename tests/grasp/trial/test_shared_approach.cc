// Trials that differ only in how they grasp share their camera image and plan
// (grasp/trial/shared_approach.h): the key tells them apart from trials that see or plan
// differently, and a trial that takes a kept approach gets the files and result it would have
// computed itself.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

#include "grasp/results/result_json.h"
#include "grasp/trial/shared_approach.h"
#include "grasp/trial/trial.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

TrialConfig blockTrial() {
  TrialConfig cfg;
  cfg.object.name = "block";
  cfg.engine = "ode";
  cfg.write_report = false;
  return cfg;
}

TEST(ApproachSharingKey, TheControlTheEngineAndThePhysicsDoNotChangeIt) {
  const TrialConfig a = blockTrial();
  TrialConfig b = a;
  b.case_id = 2;
  b.control = controlCase(2);
  b.control.timeout = 2.5;
  b.engine = "bullet";
  b.physics.solver_iterations = 10;
  b.lift_height = 0.2;
  b.id = "another";
  EXPECT_EQ(approachSharingKey(a), approachSharingKey(b));
}

TEST(ApproachSharingKey, WhatTheCameraSeesOrThePlannerReadsChangesIt) {
  const TrialConfig a = blockTrial();
  const std::string key = approachSharingKey(a);
  auto differs = [&](auto change) {
    TrialConfig b = a;
    change(b);
    return approachSharingKey(b) != key;
  };
  EXPECT_TRUE(differs([](TrialConfig& c) { c.object.name = "ball"; }));
  EXPECT_TRUE(differs([](TrialConfig& c) { c.support = 1; }));
  EXPECT_TRUE(differs([](TrialConfig& c) { c.placement.x = 1e-12; }));  // exact bits, not printed digits
  EXPECT_TRUE(differs([](TrialConfig& c) { c.placement.index = 1; }));
  EXPECT_TRUE(differs([](TrialConfig& c) { c.sampling = PlacementSampling{}; }));
  EXPECT_TRUE(differs([](TrialConfig& c) { c.seed = 2; }));
  EXPECT_TRUE(differs([](TrialConfig& c) { c.object.friction = 0.3; }));
  EXPECT_TRUE(differs([](TrialConfig& c) { c.planner.global_samples = 100; }));
  EXPECT_TRUE(differs([](TrialConfig& c) { c.planner.arm_flange = "other_flange"; }));  // not in the planner's JSON
}

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// plan.json without the planner's own wall-clock fields, wherever they are.
json withoutPlannerTiming(json j) {
  if (j.is_object()) {
    j.erase("seconds");
    j.erase("verified_per_second");
  }
  if (j.is_structured())
    for (auto& item : j) item = withoutPlannerTiming(item);
  return j;
}

TEST(ApproachMemo, ATrialTakingAKeptApproachGetsTheFilesAndResultItWouldHaveComputed) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_shared_approach_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  TrialConfig c1 = blockTrial(), c2 = blockTrial();
  c2.case_id = 2;
  ApproachMemo memo;
  const TrialResult first = runTrial(c1, GRASPSIM_ASSET_DIR, (dir / "c1").string(), &memo);
  const TrialResult shared = runTrial(c2, GRASPSIM_ASSET_DIR, (dir / "c2_shared").string(), &memo);
  const TrialResult alone = runTrial(c2, GRASPSIM_ASSET_DIR, (dir / "c2_alone").string());
  EXPECT_GT(first.phase_seconds.perceive, 0.0);
  EXPECT_EQ(shared.phase_seconds.perceive, 0.0) << "the camera image was not taken from the memo";
  EXPECT_EQ(alone.outcome, Outcome::Success);
  EXPECT_EQ(resultToJsonWithoutWallClock(shared), resultToJsonWithoutWallClock(alone));
  for (const char* file : {"camera.png", "plan.json"})
    EXPECT_EQ(bytesOf(dir / "c2_shared" / file), bytesOf(dir / "c1" / file)) << file;
  EXPECT_EQ(bytesOf(dir / "c2_shared" / "camera.png"), bytesOf(dir / "c2_alone" / "camera.png"));
  EXPECT_EQ(withoutPlannerTiming(json::parse(bytesOf(dir / "c2_shared" / "plan.json"))),
            withoutPlannerTiming(json::parse(bytesOf(dir / "c2_alone" / "plan.json"))));

  // Another support mode is not taken from the memo.
  TrialConfig other = blockTrial();
  other.support = 1;
  const TrialResult moved = runTrial(other, GRASPSIM_ASSET_DIR, (dir / "s1").string(), &memo);
  EXPECT_GT(moved.phase_seconds.perceive, 0.0);
  fs::remove_all(dir);
}

// Approaches are kept newest first up to kMaxKept of them and kMaxKeptFileBytes of their files;
// any kept one is found by its exact inputs.
TEST(ApproachMemo, KeepsTheLastFewApproachesWithinItsBounds) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_approach_memo_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto trialFiles = [&](const std::string& name, size_t plan_bytes) {
    const fs::path d = dir / name;
    fs::create_directories(d);
    std::ofstream(d / "camera.png", std::ios::binary) << "png " << name;
    std::ofstream(d / "plan.json", std::ios::binary) << std::string(plan_bytes, 'x');
    return d.string();
  };
  ApproachMemo memo;
  PlanResult plan;
  const size_t n = ApproachMemo::kMaxKept;
  for (size_t k = 0; k < n; ++k) memo.keep("inputs " + std::to_string(k), plan, trialFiles("t" + std::to_string(k), 10));
  EXPECT_EQ(memo.size(), n);
  for (size_t k = 0; k < n; ++k) {
    const SharedApproach* a = memo.find("inputs " + std::to_string(k));
    ASSERT_NE(a, nullptr) << k;
    EXPECT_EQ(a->camera_png, "png t" + std::to_string(k));
  }
  EXPECT_EQ(memo.find("inputs 1 "), nullptr) << "found by exact inputs only";
  memo.keep("one more", plan, trialFiles("more", 10));
  EXPECT_EQ(memo.size(), n);
  EXPECT_EQ(memo.find("inputs 0"), nullptr) << "the oldest goes first";
  EXPECT_NE(memo.find("inputs 1"), nullptr);
  // Files beyond the byte bound push out the older ones; the newest is always kept.
  memo.keep("big", plan, trialFiles("big", ApproachMemo::kMaxKeptFileBytes - 100));
  EXPECT_NE(memo.find("big"), nullptr);
  EXPECT_EQ(memo.find("inputs 1"), nullptr);
  EXPECT_NE(memo.find("one more"), nullptr);
  EXPECT_LT(memo.size(), n);
  memo.keep("bigger", plan, trialFiles("bigger", ApproachMemo::kMaxKeptFileBytes + 1));
  EXPECT_EQ(memo.size(), 1u);
  EXPECT_NE(memo.find("bigger"), nullptr);
  // A trial whose files cannot be read back is not kept, and the others stay.
  memo.keep("missing", plan, (dir / "no such trial").string());
  EXPECT_EQ(memo.find("missing"), nullptr);
  EXPECT_NE(memo.find("bigger"), nullptr);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace graspsim
