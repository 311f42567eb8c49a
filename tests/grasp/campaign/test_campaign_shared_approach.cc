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

namespace graspsim {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

std::map<std::string, TrialResult> runBlockCampaign(const std::string& dir, int jobs) {
  fs::remove_all(dir);
  const CampaignConfig config = campaignFromJson(json{{"objects", {"block"}}, {"supports", {0, 1}}, {"cases", {1, 2}},
                                                      {"placements", 2}, {"engine", "ode"}, {"reports", false}},
                                                 "test");
  CampaignOptions options;
  options.jobs = jobs;
  options.progress = false;
  runCampaign(config, GRASPSIM_ASSET_DIR, dir, options);
  std::map<std::string, TrialResult> by_id;
  for (const TrialResult& r : readCampaignResults(dir).results) by_id[r.trial] = r;
  fs::remove_all(dir);
  return by_id;
}

json withoutWallClock(const TrialResult& r) {
  json j = resultToJson(r);
  j.erase("wall_seconds");
  j.erase("phase_seconds");
  return j;
}

TEST(CampaignSharedApproach, TwoWorkersRunEachCasePairOnOneWorkerWithTheSameResults) {
  const std::string base = (fs::temp_directory_path() / ("graspsim_shared_" + std::to_string(::getpid()))).string();
  const auto two = runBlockCampaign(base + "_j2", 2);
  const auto one = runBlockCampaign(base + "_j1", 1);
  ASSERT_EQ(two.size(), 8u);  // 2 supports x 2 placements x 2 cases: four groups, two per worker
  ASSERT_EQ(one.size(), 8u);
  for (const auto& [id, r] : two) {
    const bool second_case = r.case_id == 2;
    EXPECT_EQ(r.phase_seconds.perceive == 0.0, second_case) << id << ": shares its case-1 trial's approach";
    EXPECT_EQ(withoutWallClock(r), withoutWallClock(one.at(id))) << id;
  }
}

}  // namespace
}  // namespace graspsim
