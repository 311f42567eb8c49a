#include "grasp/campaign/engine_comparison.h"

#include <cmath>
#include <limits>
#include <set>

#include "grasp/campaign/summary_tables.h"

namespace graspsim {

namespace {

TrialKey trialKey(const TrialResult& r) { return {r.object, r.support, r.placement.index, r.case_id, r.seed}; }

// The trial's id with its engine taken out (ids are `..._<engine>_seed<seed>`, docs/campaign-format.md).
std::string labelWithoutEngine(const TrialResult& r) {
  const std::string marker = "_" + r.engine + "_seed";
  std::string label = r.trial;
  const size_t at = label.rfind(marker);
  if (at != std::string::npos) label.replace(at, marker.size(), "_seed");
  return label;
}

EnginePairAgreement comparePair(const std::string& a, const std::string& b, const std::vector<CrossEngineTrial>& trials) {
  EnginePairAgreement p;
  p.a = a;
  p.b = b;
  for (const CrossEngineTrial& t : trials) {
    const auto ia = t.runs.find(a), ib = t.runs.find(b);
    if (ia == t.runs.end() || ib == t.runs.end()) continue;
    const TrialResult &ra = *ia->second, &rb = *ib->second;
    ++p.trials;
    p.same_success += ra.succeeded() == rb.succeeded();
    p.same_outcome += ra.outcome == rb.outcome;
    p.lift.add(ra.lift, rb.lift);
    p.slip.add(ra.slip, rb.slip);
    if (!ra.succeeded() || !rb.succeeded()) continue;
    p.epsilon.add(qualityValue(ra, &QualityRecord::epsilon), qualityValue(rb, &QualityRecord::epsilon));
    p.f.add(qualityValue(ra, &QualityRecord::f), qualityValue(rb, &QualityRecord::f));
    p.t.add(qualityValue(ra, &QualityRecord::t), qualityValue(rb, &QualityRecord::t));
  }
  return p;
}

}  // namespace

bool CrossEngineTrial::agree() const {
  int successes = 0;
  for (const auto& run : runs) successes += run.second->succeeded();
  return successes == 0 || successes == static_cast<int>(runs.size());
}

void MeanAbsDifference::add(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return;
  sum += std::abs(a - b);
  ++count;
}

double MeanAbsDifference::mean() const { return count ? sum / count : std::numeric_limits<double>::quiet_NaN(); }

double EnginePairAgreement::successAgreement() const {
  return trials ? static_cast<double>(same_success) / trials : std::numeric_limits<double>::quiet_NaN();
}

std::vector<const CrossEngineTrial*> EngineComparison::disagreements() const {
  std::vector<const CrossEngineTrial*> out;
  for (const CrossEngineTrial& t : trials)
    if (!t.agree()) out.push_back(&t);
  return out;
}

EngineComparison compareEngines(const std::vector<TrialResult>& results) {
  EngineComparison c;
  std::set<std::string> engines;
  for (const TrialResult& r : results) engines.insert(r.engine);
  if (engines.size() < 2) return c;
  c.engines.assign(engines.begin(), engines.end());
  std::map<TrialKey, CrossEngineTrial> by_key;
  std::map<std::string, std::map<int, std::vector<const TrialResult*>>> by_engine;
  for (const TrialResult& r : results) {
    CrossEngineTrial& t = by_key[trialKey(r)];
    if (t.label.empty()) t.label = labelWithoutEngine(r);
    t.runs[r.engine] = &r;  // a resumed trial's later line replaces its earlier one
    by_engine[r.engine][r.case_id].push_back(&r);
  }
  for (auto& entry : by_key) c.trials.push_back(std::move(entry.second));
  for (const auto& [engine, cases] : by_engine)
    for (const auto& [case_id, rows] : cases) c.per_engine[engine][case_id] = summarizeResults(rows);
  for (size_t i = 0; i < c.engines.size(); ++i)
    for (size_t j = i + 1; j < c.engines.size(); ++j) c.pairs.push_back(comparePair(c.engines[i], c.engines[j], c.trials));
  return c;
}

}  // namespace graspsim
