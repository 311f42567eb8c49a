// summary.json: the per-case statistics and the per object x support mode x case outcomes.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/io/durable_files.h"
#include "grasp/campaign/summary_tables.h"

namespace graspsim {

namespace {

using json = nlohmann::json;

json qualityToJson(const QualityStatistics& q) {
  return {{"QF", q.qf}, {"QT", q.qt}, {"f_zero", q.f_zero}, {"t_zero", q.t_zero}, {"mean_epsilon", q.mean_epsilon}};
}

// The flat QF, QT, f_zero, t_zero and mean_epsilon are after the hold (as before both instants
// were reported); "end_of_closing" and "after_hold" name the instant explicitly.
json statisticsToJson(const ResultStatistics& s) {
  json j = qualityToJson(s.afterHold());
  j["trials"] = s.trials;
  j["successes"] = s.successes;
  j["outcomes"] = s.outcomes;
  j["end_of_closing"] = qualityToJson(s.at_closing);
  j["after_hold"] = qualityToJson(s.afterHold());
  return j;
}

json cellToJson(const TrialResult& r) {
  return {{"outcome", outcomeName(r.outcome)}, {"x", r.placement.x}, {"y", r.placement.y}, {"yaw", r.placement.yaw}, {"f", qualityValue(r, &QualityRecord::f)},
          {"t", qualityValue(r, &QualityRecord::t)}, {"epsilon", qualityValue(r, &QualityRecord::epsilon)},
          {"trial", r.trial}};
}

json differenceToJson(const MeanAbsDifference& d) { return {{"mean", d.mean()}, {"trials", d.count}}; }

json pairToJson(const EnginePairAgreement& p) {
  return {{"engines", {p.a, p.b}},
          {"trials", p.trials},
          {"same_success", p.same_success},
          {"same_outcome", p.same_outcome},
          {"success_agreement", p.successAgreement()},
          {"mean_abs_difference",
           {{"epsilon", differenceToJson(p.epsilon)}, {"f", differenceToJson(p.f)}, {"t", differenceToJson(p.t)},
            {"lift", differenceToJson(p.lift)}, {"slip", differenceToJson(p.slip)}}}};
}

json crossTrialToJson(const CrossEngineTrial& t) {
  json runs = json::object();
  for (const auto& [engine, r] : t.runs) runs[engine] = {{"trial", r->trial}, {"outcome", outcomeName(r->outcome)}};
  return {{"trial", t.label}, {"agree", t.agree()}, {"runs", runs}};
}

// Engines side by side (docs/engine-comparison.md): per engine and case, per pair, and the
// trials the engines disagree on.
json engineComparisonToJson(const EngineComparison& c) {
  json j{{"engines", c.engines}, {"per_engine", json::object()}, {"pairs", json::array()}, {"disagreements", json::array()}};
  for (const auto& [engine, cases] : c.per_engine)
    for (const auto& [case_id, s] : cases) j["per_engine"][engine][std::to_string(case_id)] = statisticsToJson(s);
  for (const EnginePairAgreement& p : c.pairs) j["pairs"].push_back(pairToJson(p));
  for (const CrossEngineTrial* t : c.disagreements()) j["disagreements"].push_back(crossTrialToJson(*t));
  return j;
}

}  // namespace

void writeSummaryJson(const SummaryTables& t, const std::string& dir) {
  json summary{{"trials", t.results.size()}, {"outcomes", t.outcomes}, {"cases", json::object()}, {"objects", json::array()},
               {"skipped", skippedSupportsToJson(t.skipped)}};
  for (const auto& [c, s] : t.cases) summary["cases"][std::to_string(c)] = statisticsToJson(s);
  summary["placements"] = json::array();
  for (const auto& [key, s] : t.placements)
    summary["placements"].push_back({{"placement", key.first}, {"case", key.second}, {"statistics", statisticsToJson(s)}});
  for (const auto& [key, cases] : t.cells) {
    const auto& [object, support, placement, engine] = key;
    json o{{"object", object}, {"support", support}, {"placement", placement}, {"engine", engine}, {"cases", json::object()}};
    for (const auto& [c, r] : cases) o["cases"][std::to_string(c)] = cellToJson(*r);
    summary["objects"].push_back(o);
  }
  if (!t.engines.engines.empty()) summary["engines"] = engineComparisonToJson(t.engines);
  writeFileAtomically((std::filesystem::path(dir) / "summary.json").string(), summary.dump(2) + "\n");
}

}  // namespace graspsim
