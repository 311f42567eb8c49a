// A campaign runs the trials that share an approach (its cases of one object, support and
// placement) one after another on one worker (grasp/campaign/campaign.cc): with two workers each
// case-2 trial takes the camera image and plan of its case-1 trial, and gets the results a
// campaign on one worker gets.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "grasp/campaign/campaign.h"
#include "grasp/results/result_json.h"
#include "grasp/results/results_file.h"
#include "grasp/trial/trial.h"

namespace graspsim {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

CampaignConfig blockCampaign(const json& extra) {
  json j = {{"objects", {"block"}}, {"supports", {0, 1}}, {"cases", {1, 2}}, {"engine", "ode"}, {"reports", false}};
  j.update(extra);
  return campaignFromJson(j, "test");
}

std::map<std::string, TrialResult> runBlockCampaign(const CampaignConfig& config, const std::string& dir, int jobs) {
  fs::remove_all(dir);
  CampaignOptions options;
  options.jobs = jobs;
  options.progress = false;
  runCampaign(config, GRASPSIM_ASSET_DIR, dir, options);
  std::map<std::string, TrialResult> by_id;
  for (const TrialResult& r : readCampaignResults(dir).results) by_id[r.trial] = r;
  fs::remove_all(dir);
  return by_id;
}

std::string tempBase() {
  return (fs::temp_directory_path() / ("graspsim_shared_" + std::to_string(::getpid()))).string();
}

// Each case-2 trial, run on its own (no approach to share): the reference.
std::map<std::string, json> aloneCase2(const CampaignConfig& config, const std::string& dir) {
  std::map<std::string, json> alone;
  for (const PlannedTrial& t : planTrials(config, GRASPSIM_ASSET_DIR))
    if (t.config.case_id == 2) alone[t.id] = resultToJsonWithoutWallClock(runTrial(t.config, GRASPSIM_ASSET_DIR, dir + "/" + t.id));
  fs::remove_all(dir);
  return alone;
}

TEST(CampaignSharedApproach, TwoWorkersRunEachCasePairOnOneWorkerWithTheSameResults) {
  const CampaignConfig config = blockCampaign({{"placements", 2}});
  const auto two = runBlockCampaign(config, tempBase() + "_j2", 2);
  const auto alone = aloneCase2(config, tempBase() + "_alone");
  ASSERT_EQ(two.size(), 8u);  // 2 supports x 2 placements x 2 cases: four groups, two per worker
  ASSERT_EQ(alone.size(), 4u);
  int shared = 0;
  for (const auto& [id, r] : two) {
    if (r.case_id == 1) {
      EXPECT_GT(r.phase_seconds.perceive, 0.0) << id << ": a case-1 trial perceives";
      continue;
    }
    shared += r.phase_seconds.perceive == 0.0;
    EXPECT_EQ(resultToJsonWithoutWallClock(r), alone.at(id)) << id;
  }
  // A thread with no group left to start takes the case-2 trial of the group the other thread is
  // in the middle of (trial_queue.h), and plans it again: with two threads that happens at most
  // once, depending on which trials end first. Every other case-2 trial shares its approach.
  EXPECT_GE(shared, 3) << "case-2 trials sharing their case-1 trial's approach";
}

TEST(CampaignSharedApproach, CasesShareWhenSeedsArePlannedBetweenThem) {
  // Planned c1 seed 1, c1 seed 2, c2 seed 1, c2 seed 2: grouped by what they share, not by order.
  const auto one = runBlockCampaign(blockCampaign({{"supports", {0}}, {"seeds", {1, 2}}}), tempBase() + "_seeds", 1);
  ASSERT_EQ(one.size(), 4u);
  for (const auto& [id, r] : one) EXPECT_EQ(r.phase_seconds.perceive == 0.0, r.case_id == 2) << id;
}

}  // namespace
}  // namespace graspsim
