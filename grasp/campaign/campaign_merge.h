// `graspsim merge OUT SHARD_DIR...`: the shard directories of one campaign (campaign_shard.h) put
// together into OUT, the campaign directory an unsharded run of the same campaign writes: the same
// manifest (plus `merged_from`), one result line per planned trial in planned order, every trial's
// folder, the reports/ and recordings/ links, and the summaries rebuilt from the merged results.
#pragma once

#include <string>
#include <vector>

namespace graspsim {

struct MergeSummary {
  int shards = 0, trials = 0, successes = 0;
};

// Checks before anything is written, each an InputError naming the directory: every directory is
// a finished shard (a manifest with a `shard` entry, not in use by a run, a result for each of its
// trials and no other), all are shards of one campaign (the same settings and planned trials, the
// same N), each shard 1..N is given exactly once, and OUT holds no campaign yet. Writes are
// checked (StorageError) as in a run; OUT is locked while it is written.
MergeSummary mergeCampaignShards(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

}  // namespace graspsim
