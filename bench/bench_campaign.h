// Campaigns timed the way `graspsim run` runs them: runCampaign, every trial in a worker process
// of its own (grasp/campaign/trial_worker.h). Shared by the trial group (bench_trial.cc) and the
// close-lift-hold group (bench_lift.cc).
#pragma once

#include <string>
#include <vector>

#include "grasp/results/trial_result.h"

namespace graspsim::bench {

struct TimedCampaign {
  double wall = 0;        // [s] the whole runCampaign call: planning the trials, the workers, the summary
  double worker_cpu = 0;  // [s] user + sys of the worker processes it started
  int finished = 0, successes = 0;
  std::vector<TrialResult> results;  // in the campaign's planned order
  double rate() const { return finished / wall; }  // [trials/s]
  double trialWallSum() const;   // [s] of the trials' own wall_seconds
  double simulatedSum() const;   // [s] of the trials' simulated_time
};

// One campaign of `objects` (support 0, case 1, seed 1, no reports, the campaign's default trial
// settings) on `engine` with `jobs` worker processes, run in a fresh `dir` that is removed after.
TimedCampaign timeCampaign(const std::vector<std::string>& objects, const std::string& engine, int jobs,
                           const std::string& dir);

// The wall time two workers would need for these trial wall times if nothing but the order of
// the trials mattered: each trial, in order, taken by the worker that is free first.
double twoWorkerMakespan(const std::vector<double>& trial_walls);

// The first three fields of /proc/loadavg ("1.2 0.9 0.7"), "?" where there is none.
std::string loadAverage();

}  // namespace graspsim::bench
