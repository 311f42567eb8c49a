// The shard partition of a campaign (grasp/campaign/campaign_shard.h): every planned trial in
// exactly one shard, shards balanced to one trial, the split a function of the planned order alone,
// and --shard values checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "grasp/campaign/campaign.h"
#include "grasp/campaign/campaign_shard.h"

namespace graspsim {
namespace {

std::vector<PlannedTrial> trialsNamed(int n) {
  std::vector<PlannedTrial> trials;
  for (int k = 0; k < n; ++k) trials.push_back(PlannedTrial{"t" + std::to_string(k), TrialConfig{}});
  return trials;
}

TEST(CampaignShard, EveryTrialInExactlyOneShardAndShardsBalanced) {
  for (int n = 0; n <= 23; ++n)
    for (int count = 1; count <= 7; ++count) {
      const std::vector<PlannedTrial> trials = trialsNamed(n);
      std::vector<int> owners(n, 0);
      size_t smallest = trials.size(), largest = 0;
      for (int index = 1; index <= count; ++index) {
        const auto mine = shardTrials(trials, CampaignShard{index, count});
        smallest = std::min(smallest, mine.size());
        largest = std::max(largest, mine.size());
        for (const PlannedTrial* t : mine) ++owners[t - trials.data()];
        EXPECT_TRUE(std::is_sorted(mine.begin(), mine.end())) << "a shard keeps the planned order";
      }
      for (int k = 0; k < n; ++k) EXPECT_EQ(owners[k], 1) << "trial " << k << " of " << n << " in " << count << " shards";
      EXPECT_LE(largest - smallest, 1u) << n << " trials in " << count << " shards";
    }
}

TEST(CampaignShard, RoundRobinOverThePlannedOrder) {
  const std::vector<PlannedTrial> trials = trialsNamed(7);
  std::vector<std::string> ids;
  for (const PlannedTrial* t : shardTrials(trials, CampaignShard{2, 3})) ids.push_back(t->id);
  EXPECT_EQ(ids, (std::vector<std::string>{"t1", "t4"}));
  EXPECT_EQ(shardTrials(trials, CampaignShard{1, 1}).size(), 7u) << "1/1 is the whole campaign";
}

TEST(CampaignShard, ParsesIOfN) {
  EXPECT_EQ(parseShard("1/1"), (CampaignShard{1, 1}));
  EXPECT_EQ(parseShard("3/8"), (CampaignShard{3, 8}));
  EXPECT_EQ(parseShard("8/8").text(), "8/8");
}

TEST(CampaignShard, RefusesBadValuesNamingTheOption) {
  for (const char* bad : {"0/3", "4/3", "3", "", "/", "1/", "/3", "a/b", "1/3/2", "-1/3", "1/0", "+1/3", " 1/3", "1/1000000"}) {
    try {
      parseShard(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard: "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << "names the value: " << e.what();
    }
  }
}

TEST(CampaignShard, ManifestEntryRoundTrips) {
  const std::vector<PlannedTrial> trials = trialsNamed(5);
  const CampaignShard shard{2, 2};
  const nlohmann::json j = shardToJson(shard, shardTrials(trials, shard));
  EXPECT_EQ(j["trials"], (nlohmann::json{"t1", "t3"}));
  EXPECT_EQ(shardFromJson(j, "manifest.json"), shard);
  EXPECT_THROW(shardFromJson(nlohmann::json{{"index", 3}, {"count", 2}, {"trials", nlohmann::json::array()}}, "m"), InputError);
  EXPECT_THROW(shardFromJson(nlohmann::json{{"index", 1}}, "m"), InputError);
}

}  // namespace
}  // namespace graspsim
