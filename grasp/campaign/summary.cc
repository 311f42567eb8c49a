// writeCampaignSummary: every summary of a campaign directory, rebuilt from results.jsonl alone.
#include <algorithm>
#include <filesystem>
#include <limits>

#include "grasp/campaign/campaign.h"
#include "grasp/campaign/summary_tables.h"
#include "grasp/report/campaign_summary.h"
#include "grasp/results/results_file.h"
#include "render/png_io.h"

namespace graspsim {

namespace fs = std::filesystem;

SummaryTables buildSummaryTables(std::vector<TrialResult> results) {
  SummaryTables t;
  // In trial-id order, not finishing order: which trial is a cell's "last" when seeds repeat it,
  // the gallery's rows and the image then do not depend on --jobs, or on shards merged
  // (campaign_merge.h), so a merged campaign's summaries are the unsharded run's byte for byte.
  std::stable_sort(results.begin(), results.end(),
                   [](const TrialResult& a, const TrialResult& b) { return a.trial < b.trial; });
  t.results = std::move(results);
  std::map<int, std::vector<const TrialResult*>> by_case;
  std::map<std::pair<int, int>, std::vector<const TrialResult*>> by_placement;
  for (const TrialResult& r : t.results) {
    by_case[r.case_id].push_back(&r);
    by_placement[{r.placement.index, r.case_id}].push_back(&r);
    t.cells[{r.object, r.support, r.placement.index, r.engine}][r.case_id] = &r;
    ++t.outcomes[outcomeName(r.outcome)];
  }
  for (const auto& [c, rows] : by_case) t.cases[c] = summarizeResults(rows);
  for (const auto& [key, rows] : by_placement) t.placements[key] = summarizeResults(rows);
  t.engines = compareEngines(t.results);
  return t;
}

double qualityValue(const TrialResult& r, double QualityRecord::*field) {
  return r.quality ? (*r.quality).*field : std::numeric_limits<double>::quiet_NaN();
}

void writeCampaignSummary(const std::string& dir) {
  SummaryTables tables = buildSummaryTables(readCampaignResults(dir).results);
  tables.skipped = readSkippedSupports(dir);
  writeSummaryJson(tables, dir);
  writeSummaryMarkdown(tables, dir);
  try {
    render::writePng((fs::path(dir) / "summary.png").string(), report::composeCampaignSummary(tables.results));
  } catch (const std::exception&) {
    // The image is a convenience; the numbers above are the result.
  }
  writeGalleryHtml(tables, dir);
}

}  // namespace graspsim
