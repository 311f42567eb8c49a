// The campaign summary image: success rate and grasp quality per object x support mode x case,
// as a colour-coded table with totals, from the trials' typed results (grasp/results/). Every
// number in it is a ResultStatistics of summarizeResults: K of N, mean epsilon, QF and QT over
// the successful grasps, as in summary.json.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "grasp/report/report_layout.h"
#include "grasp/results/result_statistics.h"
#include "grasp/results/trial_result.h"
#include "render/image.h"

namespace graspsim::report {

struct SummaryCell {
  std::string object;                   // "" in a total over all objects
  std::optional<int> support, case_id;  // none in a total over all support modes and cases
  ResultStatistics stats;               // of the cell's trials
  PixelRect rect;                       // where the cell is in the image
};

struct CampaignSummary {
  render::ImageRGB8 image;         // at least 900 x 400; grows with the number of objects and columns
  std::vector<SummaryCell> cells;  // per object x (support, case), then the totals
};

// Results with an empty object name count under "?". Throws std::runtime_error when no GL
// context can be made. Thread-safe like the trial report. The same results in any order give the
// same pixels (summarizeResults orders by trial id).
CampaignSummary buildCampaignSummary(const std::vector<TrialResult>& results, const std::string& title = "");
render::ImageRGB8 composeCampaignSummary(const std::vector<TrialResult>& results, const std::string& title = "");

}  // namespace graspsim::report
