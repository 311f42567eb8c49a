// summary.md, shaped like the seed's results: per case K of N, QF, QT and mean epsilon; then the
// outcomes; then each object and support mode per case.
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/common/math.h"
#include "core/io/durable_files.h"
#include "grasp/campaign/summary_tables.h"
#include "grasp/results/metric_text.h"

namespace graspsim {

namespace {

std::string statisticsCells(const ResultStatistics& s) {
  return std::to_string(s.successes) + " of " + std::to_string(s.trials) + " | " + metricText(s.qf) + " | " + metricText(s.qt) +
         " | " + metricText(s.mean_epsilon) + " |";
}

void writeCaseTable(const SummaryTables& t, std::ostream& md) {
  md << "| case | successes K of N | QF | QT | mean epsilon |\n| --- | --- | --- | --- | --- |\n";
  for (const auto& [c, s] : t.cases) md << "| " << c << " | " << statisticsCells(s) << "\n";
  for (const auto& [c, s] : t.cases) {
    if (!s.f_zero && !s.t_zero) continue;
    md << "\nCase " << c << ": " << s.f_zero << " successful grasp(s) with f = 0 and " << s.t_zero
       << " with t = 0: held against gravity, but their contacts cannot resist every force (or torque) "
          "direction, e.g. all fingers below a ball's equator, so f (t) is 0 and QF (QT) infinite by "
          "definition (docs/quality.md).\n";
  }
}

// Only with several placements (docs/placements.md): placement 0 is the table centre by default.
void writePlacementTable(const SummaryTables& t, std::ostream& md) {
  if (t.placements.empty() || t.placements.rbegin()->first.first == 0) return;
  md << "\n## Per placement\n\n| placement | case | successes K of N | QF | QT | mean epsilon |\n"
        "| --- | --- | --- | --- | --- | --- |\n";
  for (const auto& [key, s] : t.placements) md << "| " << key.first << " | " << key.second << " | " << statisticsCells(s) << "\n";
}

void writeOutcomeTable(const SummaryTables& t, std::ostream& md) {
  md << "\n## Outcomes\n\n| outcome | trials |\n| --- | --- |\n";
  for (const auto& [o, n] : t.outcomes) md << "| " << o << " | " << n << " |\n";
}

std::string cellText(const TrialResult& r) {
  std::string text = outcomeName(r.outcome);
  if (r.succeeded())
    text += " (f " + metricText(qualityValue(r, &QualityRecord::f)) + ", t " + metricText(qualityValue(r, &QualityRecord::t)) + ")";
  return text;
}

void writeObjectTable(const SummaryTables& t, std::ostream& md) {
  md << "\n## Per object, support mode and placement\n\n| object | support | placement (x, y mm, yaw deg) | ";
  for (const auto& entry : t.cases) md << "case " << entry.first << " | ";
  md << "\n| --- | --- | --- | ";
  for (size_t i = 0; i < t.cases.size(); ++i) md << "--- | ";
  md << "\n";
  for (const auto& [key, cases] : t.cells) {
    const ObjectPlacement& p = cases.begin()->second->placement;
    md << "| " << std::get<0>(key) << " | " << std::get<1>(key) << " | " << std::get<2>(key) << " (" << std::lround(p.x * 1000)
       << ", " << std::lround(p.y * 1000) << ", " << std::lround(p.yaw * 180 / kPi) << ") | ";
    for (const auto& entry : t.cases) {
      const auto it = cases.find(entry.first);
      md << (it == cases.end() ? std::string() : cellText(*it->second)) << " | ";
    }
    md << "\n";
  }
}

// Where the campaign's wall-clock time went: each phase summed over the trials.
void writeTimeTable(const SummaryTables& t, std::ostream& md) {
  PhaseTimes sum;
  for (const TrialResult& r : t.results)
    for (const auto& [name, field] : phaseFields()) sum.*field += r.phase_seconds.*field;
  const double total = sum.total();
  md << "\n## Where the time went\n\nWall-clock seconds per phase, summed over the " << t.results.size()
     << " trials (on all workers).\n\n| phase | seconds | share | per trial |\n| --- | --- | --- | --- |\n";
  for (const auto& [name, field] : phaseFields())
    md << "| " << name << " | " << metricText(sum.*field) << " | " << metricText(total > 0 ? 100 * sum.*field / total : NAN, 2)
       << " % | " << metricText(t.results.empty() ? NAN : sum.*field / t.results.size()) << " |\n";
  md << "| all | " << metricText(total) << " | 100 % | " << metricText(t.results.empty() ? NAN : total / t.results.size()) << " |\n";
}

}  // namespace

void writeSummaryMarkdown(const SummaryTables& t, const std::string& dir) {
  std::ostringstream md;
  md << "# Campaign summary\n\n" << t.results.size() << " trials. QF = sqrt(mean f^-2), QT = sqrt(mean t^-2), and the "
     << "mean epsilon, over the K successful grasps (lower QF and QT are better); definitions in docs/quality.md.\n\n";
  writeCaseTable(t, md);
  writePlacementTable(t, md);
  writeOutcomeTable(t, md);
  writeObjectTable(t, md);
  writeTimeTable(t, md);
  writeFileAtomically((std::filesystem::path(dir) / "summary.md").string(), md.str());
}

}  // namespace graspsim
