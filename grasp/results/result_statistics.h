// The one definition of every aggregate over trial results (summary.json, summary.md, the summary
// image, the viewer, the parameter search): K of N, QF, QT and mean epsilon over the successful
// grasps (docs/quality.md) at the end of closing and after the hold, and outcome counts.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "grasp/results/trial_result.h"

namespace graspsim {

// Grasp quality over the K successful grasps at one instant of the trial.
struct QualityStatistics {
  double qf = 0, qt = 0;       // sqrt(mean f^-2), sqrt(mean t^-2) over the successes with a
                               // quality; NaN with none, +inf when some f (t) is 0
  int f_zero = 0, t_zero = 0;  // successes whose f (t) is 0: what makes QF (QT) infinite
  double mean_epsilon = 0;     // mean epsilon over the same successes; NaN with none
};

// The inherited quality fields are after the hold (TrialResult::quality); `at_closing` is the
// same over the same successes at the end of closing (quality_before_lift), which is the instant
// the paper measures. Every summary shows both, labelled.
struct ResultStatistics : QualityStatistics {
  int trials = 0;                       // N
  int successes = 0;                    // K
  QualityStatistics at_closing;         // at the end of closing
  std::map<std::string, int> outcomes;  // outcome name -> trials
  double successRate() const;           // K / N, NaN for N = 0
  const QualityStatistics& afterHold() const { return *this; }
};

// Takes the results in trial-id order, whatever order they come in: finishing order depends on
// the workers, and floating-point sums are not associative, so this keeps the bits the same.
ResultStatistics summarizeResults(const std::vector<const TrialResult*>& results);
ResultStatistics summarizeResults(const std::vector<TrialResult>& results);

}  // namespace graspsim
