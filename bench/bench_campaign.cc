#include "bench/bench_campaign.h"

#include <sys/resource.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "bench/bench_common.h"
#include "grasp/campaign/campaign.h"

namespace graspsim::bench {

namespace {
double childrenCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  const auto s = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  return s(u.ru_utime) + s(u.ru_stime);
}
}  // namespace

double TimedCampaign::trialWallSum() const {
  double s = 0;
  for (const TrialResult& r : results) s += r.wall_seconds;
  return s;
}

double TimedCampaign::simulatedSum() const {
  double s = 0;
  for (const TrialResult& r : results) s += r.simulated_time;
  return s;
}

TimedCampaign timeCampaign(const std::vector<std::string>& objects, const std::string& engine, int jobs,
                           const std::string& dir) {
  CampaignConfig c;
  c.name = "bench";
  c.objects = objects;
  c.supports = {0};
  c.cases = {1};
  c.engines = {engine};
  c.write_reports = false;
  std::map<std::string, TrialResult> by_id;
  std::mutex mutex;
  CampaignOptions opt;
  opt.jobs = jobs;
  opt.progress = false;
  opt.on_trial_end = [&](const TrialResult& r) {
    std::lock_guard<std::mutex> lock(mutex);
    by_id[r.trial] = r;
  };
  std::filesystem::remove_all(dir);
  TimedCampaign t;
  const double cpu0 = childrenCpuSeconds();
  const auto t0 = Clock::now();
  const CampaignSummary s = runCampaign(c, GRASPSIM_ASSET_DIR, dir, opt);
  t.wall = secondsSince(t0);
  t.worker_cpu = childrenCpuSeconds() - cpu0;
  t.finished = s.finished;
  t.successes = s.successes;
  for (const PlannedTrial& p : planTrials(c, GRASPSIM_ASSET_DIR))
    if (by_id.count(p.id)) t.results.push_back(by_id[p.id]);
  std::filesystem::remove_all(dir);
  return t;
}

double twoWorkerMakespan(const std::vector<double>& trial_walls) {
  double free_at[2] = {0, 0};
  for (double w : trial_walls) *std::min_element(free_at, free_at + 2) += w;
  return std::max(free_at[0], free_at[1]);
}

std::string loadAverage() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  if (!(f >> a >> b >> c)) return "?";
  return a + " " + b + " " + c;
}

}  // namespace graspsim::bench
