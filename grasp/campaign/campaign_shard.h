// One campaign split over machines: shard I of N runs a fixed share of the planned trials, and
// `graspsim merge` (campaign_merge.h) puts the N shard directories back together into the
// directory an unsharded run would have written (docs/campaign-format.md, "Shards").
//
// The partition: shards are numbered 1..N (like a Slurm job array --array=1-N); the planned trial
// with 0-based index k in planTrials' order belongs to shard (k mod N) + 1. It depends on the
// campaign alone (never on the machine, the time or --jobs), so every shard computes the same
// split, and round-robin keeps shards balanced: their sizes differ by at most one trial, and each
// gets a slice of every object rather than a block of slow ones.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace graspsim {

struct PlannedTrial;

struct CampaignShard {
  static constexpr int kMaxCount = 100000;  // far beyond any job array

  int index = 1;  // I, 1..count
  int count = 1;  // N

  // Whether planned trial `planned_index` (0-based, planTrials' order) is this shard's.
  bool holds(size_t planned_index) const { return static_cast<int>(planned_index % count) == index - 1; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }  // "I/N"
  bool operator==(const CampaignShard& o) const { return index == o.index && count == o.count; }
};

// "I/N" as given on the command line; anything else (not two integers, N < 1, I outside 1..N) is an
// InputError naming `where` and the rule.
CampaignShard parseShard(const std::string& text, const std::string& where = "--shard");

// The shard's trials, in planned order.
std::vector<const PlannedTrial*> shardTrials(const std::vector<PlannedTrial>& trials, const CampaignShard& shard);

// The manifest's "shard" entry: {"index": I, "count": N, "trials": [ids of this shard]}, and back
// (an InputError naming `where` for a malformed one).
nlohmann::json shardToJson(const CampaignShard& shard, const std::vector<const PlannedTrial*>& trials);
CampaignShard shardFromJson(const nlohmann::json& j, const std::string& where);

}  // namespace graspsim
