// Stochastic search over the tactile controller's parameters (the seed's "next step", docs/method.md
// Evaluation): start from a list of parameter sets, and every iteration perturb each set once and
// keep the perturbation when it scores better (a (1+1) local search per set, steps shrinking per
// iteration). A parameter set is scored by running a campaign with it (case 0: its b1 b2 b3 and
// other control fields) over the search's objects x support modes x seeds.
//
// The sets of one iteration (and the start sets) are evaluated side by side, up to --jobs campaigns
// at once sharing the workers: their perturbations are drawn before any of them runs, and nothing
// in one depends on another's result, so the search is the same one set after another would give.
//
// Everything is deterministic for a given search seed; each evaluation is a resumable campaign
// directory of its own, and search.jsonl gets one line per finished evaluation, so a search that
// dies resumes where it stopped. Format and scoring: docs/parameter-search.md.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp/campaign/campaign.h"

namespace graspsim {

// One searched field of TactileControlParams, within [lo, hi] (log: sampled and perturbed in
// log(value + offset) space, for weights spanning decades).
struct SearchParameter {
  std::string name;
  double lo = 0, hi = 1;
  bool log = false;
};

struct SearchConfig {
  std::string name = "control-search";
  // Objects, supports, seeds, engine, trial/planner overrides, fixed control fields. Its `cases`
  // are ignored: every evaluation is case 0 with the evaluated parameters.
  CampaignConfig campaign;
  std::vector<SearchParameter> parameters;  // default: b1, b2, b3 in [0, 2] (log)
  std::vector<nlohmann::json> start;        // initial sets (missing fields: the campaign's control); default: the seed's two cases
  int random_starts = 2;                    // further initial sets drawn uniformly in the ranges
  int iterations = 3;
  double step = 0.3;        // perturbation sigma in the first iteration, as a fraction of each range
  double step_decay = 0.6;  // sigma multiplier per iteration
  uint64_t seed = 1;
};

SearchConfig defaultSearchConfig();
// A search file (JSON or YAML, docs/parameter-search.md) over the defaults; InputError naming the
// file and field on anything unknown or out of range.
SearchConfig loadSearch(const std::string& path);
SearchConfig searchFromJson(const nlohmann::json& j, const std::string& where);
nlohmann::json searchToJson(const SearchConfig& s);
void validateSearch(const SearchConfig& s, const std::string& where);

// The result of one evaluated parameter set.
struct Evaluation {
  int index = 0;       // e<index> in evals/
  int iteration = 0;   // 0: a start set
  int set = 0;         // which set of the population it belongs to
  nlohmann::json params;  // the searched fields
  int trials = 0, successes = 0;
  double qf = 0, qt = 0, mean_epsilon = 0;  // NaN without successes
  bool accepted = false;  // became (or stayed, for start sets) its set's current best
  nlohmann::json toJson() const;
};
// Better: more successes; then lower QT; then lower QF (NaN counts as worst).
bool betterThan(const Evaluation& a, const Evaluation& b);

struct SearchOptions {
  int jobs = 2;          // trial workers in all: up to this many evaluations at once, sharing them
  bool resume = false;
  bool progress = true;  // a line per finished evaluation on stderr
};

struct SearchOutcome {
  std::vector<Evaluation> evaluations;  // in evaluation order
  std::vector<int> best_of_set;         // per set: index into evaluations of its best
  int best = -1;                        // index into evaluations of the overall best
};

// Runs (or resumes) the search into out_dir: search.json (the config), search.jsonl (appended per
// evaluation), evals/e<NNN>/ (a campaign each), search.md and best.json at the end.
SearchOutcome runSearch(const SearchConfig& config, const std::string& asset_dir, const std::string& out_dir,
                        const SearchOptions& options);

}  // namespace graspsim
