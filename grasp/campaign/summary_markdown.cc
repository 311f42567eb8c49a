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

std::string qualityCells(const QualityStatistics& q) {
  return metricText(q.qf) + " | " + metricText(q.qt) + " | " + metricText(q.mean_epsilon);
}

void writeZeroNote(int case_id, const char* instant, const QualityStatistics& q, std::ostream& md) {
  if (!q.f_zero && !q.t_zero) return;
  md << "\nCase " << case_id << ", " << instant << ": " << q.f_zero << " successful grasp(s) with f = 0 and " << q.t_zero
     << " with t = 0: their contacts cannot resist every force (or torque) direction, e.g. all fingers below a "
        "ball's equator, so f (t) is 0 and QF (QT) infinite by definition (docs/quality.md).\n";
}

// Quality at the end of closing (the instant the paper measures) and after the lift and hold.
void writeCaseTable(const SummaryTables& t, std::ostream& md) {
  md << "| case | successes K of N | QF end of closing | QT end of closing | mean ε end of closing | QF after hold | "
        "QT after hold | mean ε after hold |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& [c, s] : t.cases)
    md << "| " << c << " | " << s.successes << " of " << s.trials << " | " << qualityCells(s.at_closing) << " | "
       << qualityCells(s.afterHold()) << " |\n";
  for (const auto& [c, s] : t.cases) {
    writeZeroNote(c, "end of closing", s.at_closing, md);
    writeZeroNote(c, "after the hold", s.afterHold(), md);
  }
}

// Only with several placements (docs/placements.md): placement 0 is the table centre by default.
void writePlacementTable(const SummaryTables& t, std::ostream& md) {
  if (t.placements.empty() || t.placements.rbegin()->first.first == 0) return;
  md << "\n## Per placement\n\n| placement | case | successes K of N | QF end of closing | QT end of closing | "
        "mean ε end of closing | QF after hold | QT after hold | mean ε after hold |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& [key, s] : t.placements)
    md << "| " << key.first << " | " << key.second << " | " << s.successes << " of " << s.trials << " | "
       << qualityCells(s.at_closing) << " | " << qualityCells(s.afterHold()) << " |\n";
}

void writeSkipped(const SummaryTables& t, std::ostream& md) {
  if (t.skipped.empty()) return;
  md << "\n## Support modes not run\n\nRequested support indices that are not a distinct mode of the object (it has "
        "fewer distinct resting poses up to its symmetry; docs/support-poses.md): no trial was run for them.\n\n";
  for (const std::string& line : describeSkipped(t.skipped)) md << "- " << line << ": not a distinct mode\n";
}

void writeOutcomeTable(const SummaryTables& t, std::ostream& md) {
  md << "\n## Outcomes\n\n| outcome | trials |\n| --- | --- |\n";
  for (const auto& [o, n] : t.outcomes) md << "| " << o << " | " << n << " |\n";
}

std::string cellText(const TrialResult& r) {
  std::string text = outcomeName(r.outcome);
  if (!r.succeeded()) return text;
  auto ft = [](const std::optional<QualityRecord>& q) {
    return q ? "f " + metricText(q->f) + ", t " + metricText(q->t) : std::string("n/a");
  };
  text += " (closing " + ft(r.quality_before_lift) + "; hold " + ft(r.quality) + ")";
  return text;
}

void writeObjectTable(const SummaryTables& t, std::ostream& md) {
  const bool engines = !t.engines.engines.empty();  // several: a column says which ran the row
  md << "\n## Per object, support mode and placement\n\n| object | support | placement (x, y mm, yaw deg) | "
     << (engines ? "engine | " : "");
  for (const auto& entry : t.cases) md << "case " << entry.first << " | ";
  md << "\n| --- | --- | --- | " << (engines ? "--- | " : "");
  for (size_t i = 0; i < t.cases.size(); ++i) md << "--- | ";
  md << "\n";
  for (const auto& [key, cases] : t.cells) {
    const ObjectPlacement& p = cases.begin()->second->placement;
    md << "| " << std::get<0>(key) << " | " << std::get<1>(key) << " | " << std::get<2>(key) << " (" << std::lround(p.x * 1000)
       << ", " << std::lround(p.y * 1000) << ", " << std::lround(p.yaw * 180 / kPi) << ") | ";
    if (engines) md << std::get<3>(key) << " | ";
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
  int shared = 0;  // took their camera image and plan from a trial before them (shared_approach.h)
  for (const TrialResult& r : t.results) shared += r.phase_seconds.perceive == 0.0 && r.phase_seconds.plan > 0.0;
  md << "\n## Where the time went\n\nWall-clock seconds per phase, summed over the " << t.results.size()
     << " trials (on all workers).";
  if (shared > 0)
    md << " " << shared << " of them took the camera image and plan of an earlier trial of the same object, support and "
          "placement: no perception, and only the writing of camera.png and plan.json as planning.";
  md << "\n\n| phase | seconds | share | per trial |\n| --- | --- | --- | --- |\n";
  for (const auto& [name, field] : phaseFields())
    md << "| " << name << " | " << metricText(sum.*field) << " | " << metricText(total > 0 ? 100 * sum.*field / total : NAN, 2)
       << " % | " << metricText(t.results.empty() ? NAN : sum.*field / t.results.size()) << " |\n";
  md << "| all | " << metricText(total) << " | 100 % | " << metricText(t.results.empty() ? NAN : total / t.results.size()) << " |\n";
}

void writeEngineCases(const EngineComparison& c, std::ostream& md) {
  md << "\n| engine | case | successes K of N | QF end of closing | QT end of closing | mean ε end of closing | "
        "QF after hold | QT after hold | mean ε after hold |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& [engine, cases] : c.per_engine)
    for (const auto& [case_id, s] : cases)
      md << "| " << engine << " | " << case_id << " | " << s.successes << " of " << s.trials << " | "
         << qualityCells(s.at_closing) << " | " << qualityCells(s.afterHold()) << " |\n";
}

void writeEnginePairs(const EngineComparison& c, std::ostream& md) {
  md << "\nPer pair of engines, over the trials both ran: how often both succeeded or both failed, how often "
        "the outcome was the same, and the mean absolute difference of ε, f and t (after the hold, over the "
        "trials both grasped) and of lift and slip [mm] (over all).\n\n"
        "| engines | trials | success agrees | same outcome | Δε | Δf | Δt | Δlift mm | Δslip mm |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const EnginePairAgreement& p : c.pairs)
    md << "| " << p.a << " / " << p.b << " | " << p.trials << " | " << p.same_success << " ("
       << metricText(100 * p.successAgreement(), 3) << " %) | " << p.same_outcome << " | " << metricText(p.epsilon.mean())
       << " | " << metricText(p.f.mean()) << " | " << metricText(p.t.mean()) << " | " << metricText(1000 * p.lift.mean())
       << " | " << metricText(1000 * p.slip.mean()) << " |\n";
}

void writeDisagreements(const EngineComparison& c, std::ostream& md) {
  const auto disagree = c.disagreements();
  md << "\n" << disagree.size() << " of " << c.trials.size() << " trials succeeded on some engines and failed on others"
     << (disagree.empty() ? ".\n" : " (the reports side by side in index.html):\n\n");
  for (const CrossEngineTrial* t : disagree) {
    md << "- " << t->label << ":";
    for (const auto& [engine, r] : t->runs)
      md << " " << engine << " [" << outcomeName(r->outcome) << "](reports/" << r->trial << ".png)";
    md << "\n";
  }
}

// Only with several engines (docs/engine-comparison.md).
void writeEngineComparison(const SummaryTables& t, std::ostream& md) {
  if (t.engines.engines.empty()) return;
  md << "\n## Engines side by side\n\nEvery trial ran on each engine from the same plan and support pose; the "
        "case table above is over all engines together.\n";
  writeEngineCases(t.engines, md);
  writeEnginePairs(t.engines, md);
  writeDisagreements(t.engines, md);
}

}  // namespace

void writeSummaryMarkdown(const SummaryTables& t, const std::string& dir) {
  std::ostringstream md;
  md << "# Campaign summary\n\n" << t.results.size() << " trials. QF = sqrt(mean f^-2), QT = sqrt(mean t^-2), and the "
     << "mean epsilon, over the K successful grasps (lower QF and QT are better), at the end of closing (what the "
     << "paper measures) and after the lift and hold; definitions in docs/quality.md.\n\n";
  writeCaseTable(t, md);
  writeEngineComparison(t, md);
  writeSkipped(t, md);
  writePlacementTable(t, md);
  writeOutcomeTable(t, md);
  writeObjectTable(t, md);
  writeTimeTable(t, md);
  writeFileAtomically((std::filesystem::path(dir) / "summary.md").string(), md.str());
}

}  // namespace graspsim
