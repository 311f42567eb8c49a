#include "grasp/results/result_statistics.h"

#include <algorithm>
#include <cmath>

#include "grasp/quality/aggregate.h"

namespace graspsim {

double ResultStatistics::successRate() const { return trials ? double(successes) / trials : NAN; }

namespace {

// Quality statistics of the successes' quality at one instant (`which`: after the hold or at the
// end of closing); `rows` in trial-id order.
QualityStatistics qualityStatistics(const std::vector<const TrialResult*>& rows,
                                    std::optional<QualityRecord> TrialResult::*which) {
  std::vector<double> fs, ts;
  double eps_sum = 0;
  int eps_n = 0;
  for (const TrialResult* r : rows) {
    if (!r->succeeded() || !(r->*which)) continue;
    const QualityRecord& q = *(r->*which);
    if (!std::isnan(q.f)) fs.push_back(q.f);
    if (!std::isnan(q.t)) ts.push_back(q.t);
    if (!std::isnan(q.epsilon)) eps_sum += q.epsilon, ++eps_n;
  }
  QualityStatistics s;
  const auto q = aggregateQuality(fs, ts);
  s.qf = q.qf;
  s.qt = q.qt;
  s.f_zero = static_cast<int>(std::count(fs.begin(), fs.end(), 0.0));
  s.t_zero = static_cast<int>(std::count(ts.begin(), ts.end(), 0.0));
  s.mean_epsilon = eps_n ? eps_sum / eps_n : NAN;
  return s;
}

}  // namespace

ResultStatistics summarizeResults(const std::vector<const TrialResult*>& in) {
  std::vector<const TrialResult*> rows = in;
  std::stable_sort(rows.begin(), rows.end(), [](const TrialResult* a, const TrialResult* b) { return a->trial < b->trial; });
  ResultStatistics s;
  for (const TrialResult* r : rows) {
    ++s.trials;
    ++s.outcomes[outcomeName(r->outcome)];
    s.successes += r->succeeded();
  }
  static_cast<QualityStatistics&>(s) = qualityStatistics(rows, &TrialResult::quality);
  s.at_closing = qualityStatistics(rows, &TrialResult::quality_before_lift);
  return s;
}

ResultStatistics summarizeResults(const std::vector<TrialResult>& results) {
  std::vector<const TrialResult*> rows;
  rows.reserve(results.size());
  for (const TrialResult& r : results) rows.push_back(&r);
  return summarizeResults(rows);
}

}  // namespace graspsim
