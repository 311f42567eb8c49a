// The campaign's `placements` key (docs/campaign-format.md, docs/placements.md): read as a count or
// a region, every placement a trial of its own with its index in the id, bad values named.
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "grasp/campaign/campaign.h"

namespace graspsim {
namespace {

using json = nlohmann::json;

std::string errorOf(const json& j) {
  try {
    campaignFromJson(j, "c.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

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
  const CampaignConfig c = campaignFromJson(json{{"objects", {"ball"}}, {"supports", {1}}, {"cases", {2}}}, "t");
  const auto trials = planTrials(c, GRASPSIM_ASSET_DIR);
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_EQ(trials[0].id, "ball_s1_c2_bullet_seed1");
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
  EXPECT_NE(errorOf({{"placements", 0}}).find("placements"), std::string::npos);
  EXPECT_NE(errorOf({{"placements", "two"}}).find("placements"), std::string::npos);
  EXPECT_NE(errorOf({{"placements", {{"count", 2}, {"x", {0.1}}}}}).find("placements.x"), std::string::npos);
  EXPECT_NE(errorOf({{"placements", {{"x", {0.1, -0.1}}}}}).find("'x' must be [low, high]"), std::string::npos);
  EXPECT_NE(errorOf({{"placements", {{"yaw", {-4, 4}}}}}).find("full turn"), std::string::npos);
  EXPECT_NE(errorOf({{"placements", {{"where", 1}}}}).find("unknown field 'where'"), std::string::npos);
}

}  // namespace
}  // namespace graspsim
