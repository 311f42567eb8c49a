// graspsim merge OUT SHARD_DIR...: the shard directories of one campaign (`run --shard I/N`) joined
// into one campaign directory, as an unsharded run writes it (grasp/campaign/campaign_merge.h).
#include <iostream>

#include "app/commands.h"
#include "grasp/campaign/campaign_merge.h"

namespace graspsim::cli {

Runner addMergeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("merge", "Join the shard directories of one campaign (graspsim run --shard I/N) into OUT: "
                                          "manifest.json, results.jsonl in planned order, trials/, reports/, recordings/ "
                                          "and the summaries, as an unsharded run writes them. Every shard 1..N must be "
                                          "given once, finished (docs/campaign-format.md, \"Shards\").");
  auto out = std::make_shared<std::string>();
  auto dirs = std::make_shared<std::vector<std::string>>();
  cmd->add_option("OUT", *out, "The merged campaign directory (new, or without a campaign in it)")->required();
  cmd->add_option("SHARD_DIR", *dirs, "The shards' --out directories, in any order")->required();
  return [out, dirs]() {
    const MergeSummary s = mergeCampaignShards(*dirs, *out);
    std::cout << "merged " << s.shards << " shard(s): " << s.successes << " successes in " << s.trials
              << " trials\nresults: " << *out << "/summary.md, " << *out << "/results.jsonl" << std::endl;
    return 0;
  };
}

}  // namespace graspsim::cli
