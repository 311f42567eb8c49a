// A campaign's results grouped the way its summaries show them: per control case, and per
// object x support mode x placement x engine x case, and per placement x case, and with several
// engines each trial across them. Built once from results.jsonl; each output (summary_json.cc,
// summary_markdown.cc, gallery_html.cc, and the summary image in grasp/report) reads it.
#pragma once

#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "grasp/campaign/campaign_modes.h"
#include "grasp/campaign/engine_comparison.h"
#include "grasp/results/result_statistics.h"
#include "grasp/results/trial_result.h"

namespace graspsim {

struct SummaryTables {
  std::vector<TrialResult> results;                  // in trial-id order (whatever the file order)
  std::map<std::string, int> outcomes;               // over every trial
  std::map<int, ResultStatistics> cases;             // case id -> statistics of its trials
  // (placement index, case id) -> statistics of its trials: how outcomes vary with placement
  std::map<std::pair<int, int>, ResultStatistics> placements;
  // (object, support, placement index, engine) -> case id -> that trial (the last one when seeds
  // repeat a cell)
  std::map<std::tuple<std::string, int, int, std::string>, std::map<int, const TrialResult*>> cells;
  EngineComparison engines;  // with several engines: each trial's runs side by side
  std::vector<SkippedSupport> skipped;  // requested supports that are not distinct modes (manifest.json)
};

SummaryTables buildSummaryTables(std::vector<TrialResult> results);

// The outputs, each written atomically into `dir`.
void writeSummaryJson(const SummaryTables& tables, const std::string& dir);      // summary.json
void writeSummaryMarkdown(const SummaryTables& tables, const std::string& dir);  // summary.md
void writeGalleryHtml(const SummaryTables& tables, const std::string& dir);      // index.html

// The after-hold quality's value, NaN for a trial without one.
double qualityValue(const TrialResult& r, double QualityRecord::*field);

}  // namespace graspsim
