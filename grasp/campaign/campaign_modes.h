// Which of a campaign's requested support indices each object really has (docs/campaign-format.md,
// "Support modes"): an index beyond the object's distinct modes is not a distinct mode, so it is
// skipped (no trial, never padded with a repeat) and listed in the manifest and the summaries.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace graspsim {

struct CampaignConfig;

struct SkippedSupport {
  std::string object;
  int support = 0;  // the requested index
  int modes = 0;    // how many distinct modes the object has
};

// How many distinct support modes the database object has (grasp/trial/support_modes.h).
int distinctModeCount(const std::string& object, const std::string& asset_dir);

// The campaign's (object, support) pairs that are not distinct modes, in campaign order.
std::vector<SkippedSupport> skippedSupports(const CampaignConfig& c, const std::string& asset_dir);

nlohmann::json skippedSupportsToJson(const std::vector<SkippedSupport>& skipped);
// manifest.json's "skipped" list of a campaign directory; empty when there is none (older campaigns).
std::vector<SkippedSupport> readSkippedSupports(const std::string& campaign_dir);
// "ball: support 1, 2 (1 distinct mode)": one line per object.
std::vector<std::string> describeSkipped(const std::vector<SkippedSupport>& skipped);

}  // namespace graspsim
