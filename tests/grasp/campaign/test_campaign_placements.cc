// The campaign's `placements` key (docs/campaign-format.md, docs/placements.md): read as a count or
// a region, every placement a trial of its own with its index in the id, bad values named, and
// summaries that keep placements apart.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.h"
#include "grasp/campaign/campaign.h"
#include "tests/grasp/campaign/campaign_file_errors.h"
#include "grasp/campaign/summary_tables.h"

namespace graspsim {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

TEST(CampaignPlacements, ACountGivesOneTrialPerPlacementWithItsIndexInTheId) {
  const CampaignConfig c = campaignFromJson(json{{"objects", {"block"}}, {"supports", {0}}, {"cases", {1, 2}}, {"placements", 3}}, "t");
  EXPECT_EQ(c.placements.count, 3);
  EXPECT_EQ(c.placements.x_min, kPlacementXMin);
  const auto trials = planTrials(c, GRASPSIM_ASSET_DIR);
  ASSERT_EQ(trials.size(), 6u);
  EXPECT_EQ(trials[0].id, "block_s0_c1_p0_bullet_seed1");
  EXPECT_EQ(trials[1].id, "block_s0_c2_p0_bullet_seed1");
  EXPECT_EQ(trials[5].id, "block_s0_c2_p2_bullet_seed1");
  for (const auto& t : trials) {
    ASSERT_TRUE(t.config.sampling);
    EXPECT_EQ(t.config.sampling->count, 3);
  }
  EXPECT_EQ(trials[4].config.placement.index, 2);
}

TEST(CampaignPlacements, OnePlacementKeepsTheIdsAndTheManifestOfBefore) {
  const CampaignConfig c = campaignFromJson(json{{"objects", {"block"}}, {"supports", {1}}, {"cases", {2}}}, "t");
  const auto trials = planTrials(c, GRASPSIM_ASSET_DIR);
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_EQ(trials[0].id, "block_s1_c2_bullet_seed1");
  EXPECT_FALSE(campaignToJson(c).contains("placements"));
}

TEST(CampaignPlacements, ARegionIsReadAndRoundTrips) {
  const json region = {{"count", 4}, {"x", {-0.05, 0.08}}, {"y", {-0.1, 0.0}}, {"yaw", {0.0, 1.5}}, {"first_centred", false}};
  const CampaignConfig c = campaignFromJson(json{{"placements", region}}, "t");
  EXPECT_EQ(c.placements.count, 4);
  EXPECT_EQ(c.placements.x_min, -0.05);
  EXPECT_EQ(c.placements.x_max, 0.08);
  EXPECT_EQ(c.placements.y_max, 0.0);
  EXPECT_EQ(c.placements.yaw_max, 1.5);
  EXPECT_FALSE(c.placements.first_centred);
  EXPECT_EQ(campaignToJson(c)["placements"], region);
  EXPECT_EQ(campaignToJson(campaignFromJson(campaignToJson(c), "round trip")), campaignToJson(c));
}

TEST(CampaignPlacements, BadValuesAreNamed) {
  EXPECT_NE(campaignErrorOf({{"placements", 0}}).find("placements"), std::string::npos);
  EXPECT_NE(campaignErrorOf({{"placements", "two"}}).find("placements"), std::string::npos);
  EXPECT_NE(campaignErrorOf({{"placements", {{"count", 2}, {"x", {0.1}}}}}).find("placements.x"), std::string::npos);
  EXPECT_NE(campaignErrorOf({{"placements", {{"x", {0.1, -0.1}}}}}).find("'x' must be [low, high]"), std::string::npos);
  EXPECT_NE(campaignErrorOf({{"placements", {{"yaw", {-4, 4}}}}}).find("full turn"), std::string::npos);
  EXPECT_NE(campaignErrorOf({{"placements", {{"where", 1}}}}).find("unknown field 'where'"), std::string::npos);
}

TrialResult resultAt(int placement, int case_id, Outcome outcome, double t) {
  TrialResult r;
  r.trial = "block_s0_c" + std::to_string(case_id) + "_p" + std::to_string(placement) + "_ode_seed1";
  r.object = "block";
  r.engine = "ode";
  r.case_id = case_id;
  r.placement = {0.01 * placement, -0.02 * placement, 0.5 * placement, placement};
  r.outcome = outcome;
  if (outcome == Outcome::Success) r.quality = QualityRecord{true, 0.1, 0.5, t, 0.01, 9, ""};
  return r;
}

TEST(CampaignPlacements, SummariesKeepEachPlacementApart) {
  const std::vector<TrialResult> results = {resultAt(0, 1, Outcome::Success, 0.2), resultAt(0, 2, Outcome::Success, 0.4),
                                            resultAt(1, 1, Outcome::ObjectDropped, 0), resultAt(1, 2, Outcome::Success, 0.1)};
  const SummaryTables t = buildSummaryTables(results);
  ASSERT_EQ(t.cells.size(), 2u) << "one row per (object, support, placement, engine)";
  EXPECT_EQ(t.cells.at({"block", 0, 1, "ode"}).at(1)->outcome, Outcome::ObjectDropped);
  ASSERT_EQ(t.placements.size(), 4u);
  EXPECT_EQ(t.placements.at({1, 1}).successes, 0);
  EXPECT_EQ(t.placements.at({1, 2}).successes, 1);
  EXPECT_DOUBLE_EQ(t.placements.at({1, 2}).qt, 10.0);  // sqrt(mean t^-2) of one t = 0.1
  const fs::path dir = fs::temp_directory_path() / ("graspsim_placement_summary_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  writeSummaryMarkdown(t, dir.string());
  std::ifstream in(dir / "summary.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("## Per placement"), std::string::npos);
  EXPECT_NE(md.find("| block | 0 | 1 (10, -20, 29) |"), std::string::npos) << md;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace graspsim
