// The campaign summary image: success rate and grasp quality per object x support mode x case,
// as a colour-coded table with totals, from the trials' result objects (results.jsonl lines;
// fields as in result.json: object, support, case, outcome, metrics.{epsilon, f, t}).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/image.h"
#include "render/report/report_layout.h"

namespace graspsim::render::report {

struct SummaryCell {
  std::string object, support, case_id;  // "" in a total: all supports / cases (or all objects)
  int trials = 0, successes = 0;
  PixelRect rect;                        // where the cell is in the image
};

struct CampaignSummary {
  ImageRGB8 image;  // at least 900 x 400; grows with the number of objects and columns
  std::vector<SummaryCell> cells;  // per object x (support, case), then the totals
};

// Results without "object" count under "?"; any other missing field is shown as n/a. Throws
// std::runtime_error when no GL context can be made. Thread-safe like the trial report.
CampaignSummary buildCampaignSummary(const std::vector<nlohmann::json>& results, const std::string& title = "");
ImageRGB8 composeCampaignSummary(const std::vector<nlohmann::json>& results, const std::string& title = "");

// The objects of a results.jsonl file (one JSON object per line; blank lines skipped). A bad line
// is an InputError naming file:line; a truncated last line (a campaign still writing) is skipped.
std::vector<nlohmann::json> readResultsJsonl(const std::string& path);

}  // namespace graspsim::render::report
