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

}  // namespace

void writeSummaryJson(const SummaryTables& t, const std::string& dir) {
  json summary{{"trials", t.results.size()}, {"outcomes", t.outcomes}, {"cases", json::object()}, {"objects", json::array()},
               {"skipped", skippedSupportsToJson(t.skipped)}};
  for (const auto& [c, s] : t.cases) summary["cases"][std::to_string(c)] = statisticsToJson(s);
  summary["placements"] = json::array();
  for (const auto& [key, s] : t.placements)
    summary["placements"].push_back({{"placement", key.first}, {"case", key.second}, {"statistics", statisticsToJson(s)}});
  for (const auto& [key, cases] : t.cells) {
    const auto& [object, support, placement] = key;
    json o{{"object", object}, {"support", support}, {"placement", placement}, {"cases", json::object()}};
    for (const auto& [c, r] : cases) o["cases"][std::to_string(c)] = cellToJson(*r);
    summary["objects"].push_back(o);
  }
  writeFileAtomically((std::filesystem::path(dir) / "summary.json").string(), summary.dump(2) + "\n");
}

}  // namespace graspsim
