// Group "search": a parameter search as `graspsim search` runs it (runSearch: evaluations side by
// side on kept worker processes, grasp/search/parameter_search.h), the bundled search-example.yaml
// cut to one iteration (8 evaluations of 4 trials), with --jobs 1 and --jobs 2 in alternated
// rounds; the ratio is the scaling. Each round also checks that both sides logged the same
// search.jsonl (the search's results must not depend on --jobs).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bench/bench_campaign.h"
#include "bench/bench_common.h"
#include "grasp/results/results_file.h"
#include "grasp/search/parameter_search.h"

namespace graspsim::bench {

namespace {

struct TimedSearch {
  double wall = 0;            // [s] the whole runSearch call
  int evaluations = 0, trials = 0;
  int shared = 0;             // trials that took their approach from their worker's memory
  double trial_wall_sum = 0;  // [s] of the trials' own wall_seconds
  std::string log;            // search.jsonl
};

std::string fileText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TimedSearch timeSearch(const SearchConfig& config, int jobs, const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir);
  SearchOptions options;
  options.jobs = jobs;
  options.progress = false;
  TimedSearch t;
  const auto t0 = Clock::now();
  const SearchOutcome out = runSearch(config, GRASPSIM_ASSET_DIR, dir.string(), options);
  t.wall = secondsSince(t0);
  t.evaluations = static_cast<int>(out.evaluations.size());
  for (const auto& eval : std::filesystem::directory_iterator(dir / "evals"))
    for (const TrialResult& r : readCampaignResults(eval.path().string()).results) {
      ++t.trials;
      t.shared += r.phase_seconds.perceive == 0;
      t.trial_wall_sum += r.wall_seconds;
    }
  t.log = fileText(dir / "search.jsonl");
  std::filesystem::remove_all(dir);
  return t;
}

}  // namespace

void runSearchGroup(const Options& o, std::vector<Row>& rows) {
  SearchConfig config = loadSearch(std::string(GRASPSIM_ASSET_DIR) + "/campaigns/search-example.yaml");
  config.iterations = 1;
  const auto base = std::filesystem::temp_directory_path() / "graspsim_bench_search";
  const int rounds = o.quick ? 1 : 2;
  const std::string load0 = loadAverage();
  std::vector<double> rate[3], ratio, busy[3];
  int shared[3] = {0, 0, 0}, trials = 0, evaluations = 0;
  for (int round = 0; round < rounds; ++round) {
    TimedSearch side[3];
    for (int jobs : sidesInRunOrder(round)) {
      side[jobs] = timeSearch(config, jobs, base / ("j" + std::to_string(jobs)));
      const TimedSearch& t = side[jobs];
      rate[jobs].push_back(t.evaluations / t.wall);
      busy[jobs].push_back(t.trial_wall_sum / (jobs * t.wall));
      shared[jobs] += t.shared;
      std::fprintf(stderr, "  search: --jobs %d, %d evaluations (%d trials, %d with a remembered approach) in %.1f s, load %s\n", jobs,
                   t.evaluations, t.trials, t.shared, t.wall, loadAverage().c_str());
    }
    if (side[1].log != side[2].log) throw std::runtime_error("search.jsonl differs between --jobs 1 and --jobs 2");
    ratio.push_back(rate[2].back() / rate[1].back());
    trials += side[1].trials;
    evaluations += side[1].evaluations;
  }
  char buf[600];
  std::snprintf(buf, sizeof buf,
                "assets/campaigns/search-example.yaml with iterations 1: %d evaluations of %d trials, ODE, no reports or recordings; "
                "%d rounds per side, sides alternated; search.jsonl identical on both sides; load %s at the start, %s at the end",
                evaluations / rounds, evaluations ? trials / evaluations : 0, rounds, load0.c_str(), loadAverage().c_str());
  const std::string common = buf;
  auto sideNote = [&](int jobs) {
    char b[300];
    std::snprintf(b, sizeof b, "; trials with a remembered approach %d of %d; workers busy (trials' summed walls / jobs x wall) median %.2f",
                  shared[jobs], trials, Stats::of(busy[jobs]).median);
    return std::string(b);
  };
  rows.push_back({"search", "parameter search (ode), --jobs 1", "evaluations/s", Stats::of(rate[1]), "", {}, common + sideNote(1)});
  rows.push_back({"search", "parameter search (ode), --jobs 2", "evaluations/s", Stats::of(rate[2]), "--jobs 2 / --jobs 1",
                  Stats::of(ratio), "the searches of the row above" + sideNote(2)});
}

}  // namespace graspsim::bench
