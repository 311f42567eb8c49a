// Group 4, trial throughput: full trials (camera image, plan, approach, close, lift, hold,
// evaluate) per second through runCampaign on 1 and 2 workers; the ratio is the scaling.
#include <cstdio>
#include <filesystem>

#include "bench/bench_common.h"
#include "grasp/campaign/campaign.h"

namespace graspsim::bench {

namespace {

void runTrials(const Options& o, std::vector<Row>& rows, const std::string& engine) {
  CampaignConfig c;
  c.name = "bench";
  c.objects = {"block", "ball"};
  c.supports = {0};
  c.cases = {1};
  c.engines = {engine};
  c.write_reports = false;
  const int planned = static_cast<int>(c.objects.size());
  const auto base = std::filesystem::temp_directory_path() / "graspsim_bench_trials";
  const int rounds = o.quick ? 1 : 3;
  std::vector<double> one, two, ratio;
  int successes1 = 0, successes2 = 0;
  for (int r = 0; r < rounds; ++r) {
    double rate[3] = {0, 0, 0};
    for (int jobs : {1, 2}) {
      const auto dir = base / ("r" + std::to_string(r) + "_j" + std::to_string(jobs));
      std::filesystem::remove_all(dir);
      CampaignOptions opt;
      opt.jobs = jobs;
      opt.progress = false;
      const auto t0 = Clock::now();
      const CampaignSummary s = runCampaign(c, GRASPSIM_ASSET_DIR, dir.string(), opt);
      const double dt = secondsSince(t0);
      rate[jobs] = s.finished / dt;
      (jobs == 1 ? successes1 : successes2) = s.successes;
      std::fprintf(stderr, "  trials (%s): %d workers, %d/%d finished in %.2f s (%d successes)\n", engine.c_str(), jobs, s.finished,
                   planned, dt, s.successes);
      std::filesystem::remove_all(dir);
    }
    one.push_back(rate[1]), two.push_back(rate[2]), ratio.push_back(rate[2] / rate[1]);
  }
  char note[200];
  std::snprintf(note, sizeof note, "objects block+ball, support 0, case 1, engine %s, no reports; %d rounds; successes %d (1 worker), %d (2)",
                engine.c_str(), rounds, successes1, successes2);
  rows.push_back({"trial", "full trials (" + engine + "), 1 worker", "trials/s", Stats::of(one), "", {}, note});
  rows.push_back({"trial", "full trials (" + engine + "), 2 workers", "trials/s", Stats::of(two), "2 workers / 1 worker", Stats::of(ratio), note});
}

}  // namespace

// The brief's configuration is ODE; Bullet (full mode only) shows whether ODE's process-wide solve
// lock (core/physics/ode/README.md, "Determinism and threads") is what limits the scaling.
void runTrialGroup(const Options& o, std::vector<Row>& rows) {
  runTrials(o, rows, "ode");
  if (!o.quick) runTrials(o, rows, "bullet");
}

}  // namespace graspsim::bench
