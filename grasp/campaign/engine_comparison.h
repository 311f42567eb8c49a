// Engines side by side (docs/engine-comparison.md): a campaign that runs every trial on several
// engines (`engines: [bullet, ode, mujoco]`) asks whether an outcome is a property of the grasp or
// of the engine. This pairs each trial's runs across engines and measures how often the engines
// agree and by how much their numbers differ. Built from the typed results alone; summary.json,
// summary.md and index.html show it.
#pragma once

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "grasp/results/result_statistics.h"
#include "grasp/results/trial_result.h"

namespace graspsim {

// What makes two results the same trial on different engines.
using TrialKey = std::tuple<std::string, int, int, int, uint64_t>;  // object, support, placement, case, seed

// One trial as each engine ran it.
struct CrossEngineTrial {
  std::string label;                                // "mug_s0_c1_p1_seed1": the trial id without the engine
  std::map<std::string, const TrialResult*> runs;   // engine -> its result
  bool agree() const;                               // every engine that ran it succeeded, or none did
};

// A mean of |a - b| over the trials where both engines have the value.
struct MeanAbsDifference {
  double sum = 0;
  int count = 0;
  void add(double a, double b);  // ignores NaN on either side
  double mean() const;           // NaN with count 0
};

struct EnginePairAgreement {
  std::string a, b;       // engine names, a < b
  int trials = 0;         // trials both ran
  int same_success = 0;   // both succeeded or both failed
  int same_outcome = 0;   // the same outcome (success, slipped, missed, ...)
  // Over the trials both grasped with a quality after the hold (epsilon, f, t [1]), and over all
  // trials both ran (lift, slip [m]).
  MeanAbsDifference epsilon, f, t, lift, slip;
  double successAgreement() const;  // same_success / trials, NaN for none
};

struct EngineComparison {
  std::vector<std::string> engines;               // sorted
  std::map<std::string, std::map<int, ResultStatistics>> per_engine;  // engine -> case id -> its trials
  std::vector<EnginePairAgreement> pairs;         // every pair of engines, in name order
  std::vector<CrossEngineTrial> trials;           // in key order
  std::vector<const CrossEngineTrial*> disagreements() const;  // the trials where !agree()
};

// Empty `engines` when the results come from fewer than two engines. The results must outlive
// the comparison (it points into them).
EngineComparison compareEngines(const std::vector<TrialResult>& results);

}  // namespace graspsim
