#include "grasp/campaign/campaign_shard.h"

#include <cctype>

#include "core/common/error.h"
#include "grasp/campaign/campaign.h"

namespace graspsim {

namespace {
[[noreturn]] void badShard(const std::string& where, const std::string& what) {
  throw InputError(SourceLoc{where, 0}, what);
}

// A positive decimal integer of at most 6 digits, or -1.
int smallCount(const std::string& digits) {
  if (digits.empty() || digits.size() > 6) return -1;
  for (char c : digits)
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
  return std::stoi(digits);
}
}  // namespace

CampaignShard parseShard(const std::string& text, const std::string& where) {
  const size_t slash = text.find('/');
  const std::string form = "expected I/N (shard I of N, 1 <= I <= N, e.g. 2/8), got '" + text + "'";
  if (slash == std::string::npos) badShard(where, form);
  const int index = smallCount(text.substr(0, slash)), count = smallCount(text.substr(slash + 1));
  if (index < 0 || count < 0) badShard(where, form);
  if (count < 1 || count > CampaignShard::kMaxCount)
    badShard(where, "the number of shards N must be in 1.." + std::to_string(CampaignShard::kMaxCount) + ", got '" + text + "'");
  if (index < 1 || index > count)
    badShard(where, "the shard index I must be in 1.." + std::to_string(count) + " (shards are numbered from 1), got '" + text + "'");
  return CampaignShard{index, count};
}

std::vector<const PlannedTrial*> shardTrials(const std::vector<PlannedTrial>& trials, const CampaignShard& shard) {
  std::vector<const PlannedTrial*> mine;
  for (size_t k = 0; k < trials.size(); ++k)
    if (shard.holds(k)) mine.push_back(&trials[k]);
  return mine;
}

nlohmann::json shardToJson(const CampaignShard& shard, const std::vector<const PlannedTrial*>& trials) {
  nlohmann::json ids = nlohmann::json::array();
  for (const PlannedTrial* t : trials) ids.push_back(t->id);
  return {{"index", shard.index}, {"count", shard.count}, {"trials", ids}};
}

CampaignShard shardFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("index") || !j.contains("count") || !j["index"].is_number_integer() ||
      !j["count"].is_number_integer() || !j.value("trials", nlohmann::json()).is_array())
    badShard(where, "malformed \"shard\" entry (expected index, count and trials)");
  return parseShard(std::to_string(j["index"].get<int>()) + "/" + std::to_string(j["count"].get<int>()), where);
}

}  // namespace graspsim
