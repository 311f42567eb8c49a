// Group 4, trial throughput: full trials (camera image, plan, approach, close, lift, hold,
// evaluate) of the database's mesh objects per second, run as `graspsim run` runs them
// (runCampaign: each trial in a worker process of its own), on 1 and 2 workers per engine; the
// ratio is the scaling. --trial-objects all runs every mesh object of the paper set.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "bench/bench_campaign.h"
#include "bench/bench_common.h"
#include "core/physics/physics_engine.h"
#include "grasp/trial/object_scene.h"

namespace graspsim::bench {

namespace {

// The default subset: a can, a hollow tapered cup, a curved banana lying on its side and a tube
// standing on its cap, all grasped at support 0 (the mug has no approach there: a trial without
// dynamics), the two longer first; four trials per round, so two workers get two each.
const std::vector<std::string> kDefaultObjects = {"soda_can", "cup", "banana", "tube"};

// "a,b,c" as its names.
std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream s(list);
  for (std::string name; std::getline(s, name, ',');) names.push_back(name);
  return names;
}

// The paper set's objects but the two the trial rows used before (block and ball: simple hulls).
std::vector<std::string> meshObjects(const Options& o) {
  if (o.trial_objects.empty()) return kDefaultObjects;
  if (o.trial_objects != "all") return splitList(o.trial_objects);
  std::vector<std::string> names = databaseObjects(GRASPSIM_ASSET_DIR, "paper");
  names.erase(std::remove_if(names.begin(), names.end(), [](const std::string& n) { return n == "block" || n == "ball"; }),
              names.end());
  return names;
}

std::string joined(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

// What the rounds of one engine gave, per side (1 and 2 workers).
struct Rounds {
  std::vector<double> rate[3], ratio, mean_wall, ideal;
  double cpu[3] = {0, 0, 0}, simulated = 0, overhead = 0;
  int trials = 0, successes[3] = {0, 0, 0};
  std::string outcomes;  // per object, of the last 1-worker round
};

void record(Rounds& r, int jobs, const TimedCampaign& t) {
  r.rate[jobs].push_back(t.rate());
  r.cpu[jobs] += t.worker_cpu;
  r.successes[jobs] += t.successes;
  if (jobs != 1) return;
  r.trials += t.finished;
  r.mean_wall.push_back(t.trialWallSum() / t.finished);
  r.simulated += t.simulatedSum();
  r.overhead += t.wall - t.trialWallSum();
  std::vector<double> walls;
  r.outcomes.clear();
  for (const TrialResult& x : t.results) {
    walls.push_back(x.wall_seconds);
    r.outcomes += (r.outcomes.empty() ? "" : ", ") + x.object + " " + outcomeName(x.outcome);
  }
  r.ideal.push_back(t.trialWallSum() / twoWorkerMakespan(walls));
}

void runTrials(const Options& o, std::vector<Row>& rows, const std::string& engine) {
  const std::vector<std::string> objects = meshObjects(o);
  const auto base = std::filesystem::temp_directory_path() / "graspsim_bench_trials";
  const int rounds = 3;
  const std::string load0 = loadAverage();
  Rounds r;
  for (int round = 0; round < rounds; ++round) {
    double rate[3] = {0, 0, 0};
    for (int jobs : sidesInRunOrder(round)) {
      const TimedCampaign t = timeCampaign(objects, engine, jobs, (base / ("j" + std::to_string(jobs))).string());
      rate[jobs] = t.rate();
      record(r, jobs, t);
      std::string walls;
      for (const TrialResult& x : t.results) walls += " " + x.object + " " + std::to_string(x.wall_seconds).substr(0, 4) + " s";
      std::fprintf(stderr, "  trials (%s): %d worker(s), %d/%zu in %.1f s, %d successes, child processes' CPU %.1f s, load %s;%s\n",
                   engine.c_str(), jobs, t.finished, objects.size(), t.wall, t.successes, t.worker_cpu, loadAverage().c_str(),
                   walls.c_str());
    }
    r.ratio.push_back(rate[2] / rate[1]);
  }
  const double n = std::max(1, r.trials);  // no trial finished: the rows say 0 of 0, not NaN
  char buf[600];
  std::snprintf(buf, sizeof buf,
                "objects %s, support 0, case 1, seed 1, engine %s, no reports, worker processes (runCampaign); %d rounds of %zu "
                "trials per side, sides alternated; load %s at the start, %s at the end",
                joined(objects, "+").c_str(), engine.c_str(), rounds, objects.size(), load0.c_str(), loadAverage().c_str());
  const std::string common = buf;
  std::snprintf(buf, sizeof buf, "; successes %d of %d (1 worker), %d (2); %s", r.successes[1], r.trials, r.successes[2],
                r.outcomes.c_str());
  rows.push_back({"trial", "mesh trials (" + engine + "), 1 worker", "trials/s", Stats::of(r.rate[1]), "", {}, common + buf});
  std::snprintf(buf, sizeof buf, "; %.2f s simulated per trial; child processes' CPU (workers and mesh imports) per trial %.2f s (1 worker), %.2f s (2); campaign "
                "overhead (wall - the trials' own walls, 1 worker) %.2f s per campaign", r.simulated / n, r.cpu[1] / n,
                r.cpu[2] / n, r.overhead / rounds);
  const std::string same = "the trials and load of the row above";
  rows.push_back({"trial", "mesh trial wall (" + engine + "), mean per trial, 1 worker", "s", Stats::of(r.mean_wall), "", {},
                  same + buf});
  std::snprintf(buf, sizeof buf, "; scaling the trials' order allows (each 1-worker trial wall to the first free worker): "
                "median %.2f", Stats::of(r.ideal).median);
  rows.push_back({"trial", "mesh trials (" + engine + "), 2 workers", "trials/s", Stats::of(r.rate[2]), "2 workers / 1 worker",
                  Stats::of(r.ratio), same + buf});
}

}  // namespace

// Every engine: ODE (the campaigns' engine), Bullet and MuJoCo where it is built; or those of
// --trial-engines.
void runTrialGroup(const Options& o, std::vector<Row>& rows) {
  const std::vector<std::string> engines = availableEngines();
  const std::vector<std::string> asked = splitList(o.trial_engines);
  for (const std::string& name : asked)
    if (!std::count(engines.begin(), engines.end(), name))
      throw std::invalid_argument("--trial-engines: no engine '" + name + "' in this build (" + joined(engines, ", ") + ")");
  for (const char* engine : {"ode", "bullet", "mujoco"})
    if (std::count(engines.begin(), engines.end(), engine) && (asked.empty() || std::count(asked.begin(), asked.end(), engine)))
      runTrials(o, rows, engine);
}

}  // namespace graspsim::bench
