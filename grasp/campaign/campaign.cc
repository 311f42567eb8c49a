#include "grasp/campaign/campaign.h"

#include <atomic>
#include <chrono>
#include <exception>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "core/physics/physics_engine.h"
#include "core/io/config_file.h"
#include "core/io/strict_json.h"
#include "grasp/campaign/campaign_heights.h"
#include "grasp/campaign/campaign_modes.h"
#include "core/io/durable_files.h"
#include "grasp/campaign/result_store.h"
#include "grasp/campaign/trial_queue.h"
#include "grasp/campaign/trial_worker.h"
#include "grasp/results/result_json.h"
#include "grasp/control/control_json.h"
#include "grasp/planning/plan_json.h"
#include "grasp/trial/shared_approach.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {
[[noreturn]] void bad(const std::string& where, const std::string& what) { throw InputError(SourceLoc{where, 0}, what); }

// The TrialConfig fields a campaign's `trial` object may override (docs/campaign-format.md).
void readTrialOverrides(const json& j, TrialConfig& c, const FieldPath& where) {
  FieldReader r(j, where);
  r.numberFields({{"lift_height", &c.lift_height}, {"lift_speed", &c.lift_speed}, {"hold_time", &c.hold_time},
                  {"slip_threshold", &c.slip_threshold}, {"approach_speed", &c.approach_speed},
                  {"control_period", &c.control_period}, {"record_rate", &c.record_rate},
                  {"wall_timeout", &c.wall_timeout}, {"dt", &c.physics.dt},
                  {"contact_stiffness", &c.physics.contact.stiffness}});
  c.free_space_kinematic = r.boolean("free_space_kinematic", c.free_space_kinematic);
  c.physics.contact.max_contacts_per_pair =
      r.integer("max_contacts_per_pair", c.physics.contact.max_contacts_per_pair, IntRange{1, 64});
  c.physics.solver_iterations = r.integer("solver_iterations", c.physics.solver_iterations, IntRange{1, 1000});
  r.finish();
}

// `placements`: a count (the default region and yaw range) or an object (docs/placements.md).
PlacementSampling readPlacements(FieldReader& r, PlacementSampling p) {
  if (!r.has("placements")) return p;
  if (r.value().at("placements").is_number_integer()) {
    p.count = r.integer("placements", p.count, IntRange{1, 100});
    return p;
  }
  FieldReader o = r.object("placements");
  p.count = o.integer("count", p.count, IntRange{1, 100});
  const auto range = [&o](const char* key, double& lo, double& hi) {
    const std::vector<double> v = o.numbers(key, {lo, hi}, Length::exactly(2));
    lo = v[0];
    hi = v[1];
  };
  range("x", p.x_min, p.x_max);
  range("y", p.y_min, p.y_max);
  range("yaw", p.yaw_min, p.yaw_max);
  p.first_centred = o.boolean("first_centred", p.first_centred);
  o.finish();
  return p;
}

json placementsToJson(const PlacementSampling& p) {
  return {{"count", p.count}, {"x", {p.x_min, p.x_max}}, {"y", {p.y_min, p.y_max}},
          {"yaw", {p.yaw_min, p.yaw_max}}, {"first_centred", p.first_centred}};
}

// `engine` (one) or `engines` (several, side by side), not both.
std::vector<std::string> readEngines(FieldReader& r, std::vector<std::string> engines) {
  if (r.has("engine") && r.has("engines")) (r.where() / "engines").fail("give `engine` or `engines`, not both");
  if (r.has("engine")) return {r.string("engine", "")};
  if (!r.has("engines")) return engines;
  engines = r.strings("engines", engines);
  if (engines.empty()) (r.where() / "engines").fail("needs at least one engine");
  for (size_t i = 0; i < engines.size(); ++i)
    if (std::find(engines.begin(), engines.begin() + i, engines[i]) != engines.begin() + i)
      (r.where() / "engines").fail("lists '" + engines[i] + "' twice");
  return engines;
}

// What every planned trial starts from before the campaign's overrides.
TrialConfig trialBase() {
  TrialConfig t;
  t.planner.threads = 1;  // the campaign's workers use the cores
  return t;
}
}  // namespace

CampaignConfig readCampaign(FieldReader& r, CampaignConfig c) {
  c.name = r.string("name", c.name);
  c.objects = r.strings("objects", c.objects);
  c.supports = r.integers("supports", c.supports);
  c.cases = r.integers("cases", c.cases);
  c.seeds = r.integers("seeds", c.seeds);
  c.engines = readEngines(r, c.engines);
  c.placements = readPlacements(r, c.placements);
  // Kept as given (the manifest records them); validateCampaign checks them against their readers.
  for (auto [key, overrides] : {std::pair{"trial", &c.trial}, {"planner", &c.planner}, {"control", &c.control}})
    if (r.has(key)) *overrides = r.object(key).value();
  c.write_reports = r.boolean("reports", c.write_reports);
  c.write_recordings = r.boolean("recordings", c.write_recordings);
  r.finish();
  validateCampaign(c, r.where());
  return c;
}

CampaignConfig campaignFromJson(const json& j, const FieldPath& where) {
  FieldReader r(j, where);
  return readCampaign(r, CampaignConfig{});
}

void validateCampaign(const CampaignConfig& c, const FieldPath& where) {
  if (c.supports.empty() || c.cases.empty() || c.seeds.empty()) where.fail("supports, cases and seeds must not be empty");
  for (int s : c.supports)
    if (s < 0 || s > 20) (where / "supports").fail("each must be in 0..20");
  bool custom = false;
  for (int k : c.cases) {
    if (k < 0 || k > 2) (where / "cases").fail("each must be 1, 2, or 0 (the weights of `control`)");
    custom = custom || k == 0;
  }
  for (const char* w : {"b1", "b2", "b3"})
    if (c.control.contains(w) && !custom)
      (where / "control" / w).fail("the weights apply to case 0 only (cases 1 and 2 fix them); add 0 to cases");
  validateAt(where / "placements", [&] { c.placements.validate(); });
  // The overrides as planTrials applies them, so a bad one is named here, with the file.
  TrialConfig probe = trialBase();
  readTrialOverrides(c.trial, probe, where / "trial");
  controlParamsFromJson(c.control, probe.control, where / "control");
  validateAt(where / "control", [&] { probe.control.validate(); });
  plannerConfigFromJson(c.planner, probe.planner, where / "planner");
}

CampaignConfig loadCampaign(const std::string& path) { return campaignFromJson(readConfigFile(path, "campaign file"), path); }

json campaignToJson(const CampaignConfig& c) {
  json j{{"name", c.name},   {"objects", c.objects}, {"supports", c.supports}, {"cases", c.cases},
          {"seeds", c.seeds}, {"trial", c.trial},       {"planner", c.planner},
          {"control", c.control}, {"reports", c.write_reports}};
  // Written only when off, so the manifests of campaigns from before the switch resume as before.
  if (!c.write_recordings) j["recordings"] = false;
  // One engine as `engine`, as manifests were before engines side by side (so --resume of older
  // campaigns matches).
  if (c.engines.size() == 1) j["engine"] = c.engines.front();
  else j["engines"] = c.engines;
  // Written only when it is not the single centred placement, so the manifests of campaigns from
  // before placements (and their --resume) stay as they were.
  const PlacementSampling single;
  if (placementsToJson(c.placements) != placementsToJson(single)) j["placements"] = placementsToJson(c.placements);
  return j;
}

std::string enginesLabel(const CampaignConfig& c) {
  std::string label;
  for (const std::string& e : c.engines) label += (label.empty() ? "" : "+") + e;
  return label;
}

namespace {
// One trial of the campaign with its overrides applied and its id.
PlannedTrial plannedTrial(const CampaignConfig& c, const std::string& object, int support, int placement, int case_id,
                          uint64_t seed, const std::string& engine) {
  PlannedTrial t{"", trialBase()};
  t.config.object.name = object;
  t.config.support = support;
  t.config.sampling = c.placements;  // drawn in the trial, from (seed, object, index) alone
  t.config.placement.index = placement;
  t.config.case_id = case_id;
  t.config.engine = engine;
  t.config.seed = seed;
  readTrialOverrides(c.trial, t.config, FieldPath("campaign", "trial"));
  controlParamsFromJson(c.control, t.config.control, FieldPath("campaign", "control"));
  t.config.applyCase();
  plannerConfigFromJson(c.planner, t.config.planner, FieldPath("campaign", "planner"));
  t.config.write_report = c.write_reports;
  t.config.write_recording = c.write_recordings;
  t.id = t.config.defaultId();
  t.config.id = t.id;
  t.config.validate();
  return t;
}
}  // namespace

std::vector<PlannedTrial> planTrials(const CampaignConfig& c, const std::string& asset_dir) {
  const auto available = availableEngines();
  for (const std::string& engine : c.engines)
    if (std::find(available.begin(), available.end(), engine) == available.end())
      bad(c.engines.size() == 1 ? "engine" : "engines", "unknown physics engine '" + engine + "'");
  const std::vector<std::string> objects = c.objects.empty() ? databaseObjects(asset_dir) : c.objects;
  const auto known = objectNames(asset_dir);  // foreign objects run when a campaign names them
  std::vector<PlannedTrial> out;
  for (const auto& object : objects) {
    if (std::find(known.begin(), known.end(), object) == known.end()) bad("objects", "no database or foreign object '" + object + "'");
    // Requested supports beyond the object's distinct modes are skipped (campaign_modes.h).
    const int modes = distinctModeCount(object, asset_dir);
    for (int support : c.supports) {
      if (support >= modes) continue;
      for (int placement = 0; placement < c.placements.count; ++placement)
        for (int case_id : c.cases)
          for (uint64_t seed : c.seeds)
            // The same trial on each engine next to each other: planned alike (planning is
            // engine-independent), from the same stored support pose.
            for (const std::string& engine : c.engines)
              out.push_back(plannedTrial(c, object, support, placement, case_id, seed, engine));
    }
  }
  return out;
}

namespace {

// The watchdog's allowance beyond the trial's own wall_timeout (which only the physics steps
// check): settling, rendering, planning and the report.
constexpr double kWatchdogGrace = 120;  // [s]

std::string trialDir(const std::string& out_dir, const std::string& id) { return (fs::path(out_dir) / "trials" / id).string(); }

void clearTrialDir(const std::string& dir) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (ec) throw StorageError("cannot clear '" + dir + "': " + ec.message());
}

// A trial that ended without its worker's result (a crash, the watchdog): its result line, also
// written as the trial folder's result.json.
TrialResult endedWithout(const PlannedTrial& t, const std::string& dir, Outcome outcome, const std::string& detail) {
  TrialConfig config = t.config;
  config.applyCase();
  TrialResult r = resultIdentity(config);
  r.outcome = outcome;
  r.detail = detail;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw StorageError("cannot create '" + dir + "': " + ec.message());
  writeFileAtomically((fs::path(dir) / "result.json").string(), resultToJson(r).dump(2) + "\n");
  return r;
}

std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", s);
  return b;
}

// One trial in the thread's worker (trial_worker.h), its folder cleared before each attempt: a
// crashed worker is retried once in a fresh one; a second crash, or the watchdog, is the result.
// A worker that could not write throws StorageError: the campaign stops.
TrialResult runTrialInWorkers(const PlannedTrial& t, TrialWorker& worker, const std::string& out_dir,
                              const CampaignOptions& options) {
  const std::string dir = trialDir(out_dir, t.id);
  WorkerJob job{t.id, 1, 0, static_cast<bool>(options.on_frame)};
  job.timeout = options.trial_timeout > 0 ? options.trial_timeout : t.config.wall_timeout + kWatchdogGrace;
  // With a frame observer (the live viewer) the trial is announced at its first frame: by then the
  // worker has written the trial's scene.xml, which the viewer asks for as soon as it hears of it.
  bool announced = false;
  std::function<void(const RecordedFrame&)> frames;
  if (options.on_frame)
    frames = [&](const RecordedFrame& f) {
      if (!announced && options.on_trial_start) options.on_trial_start(t.id);
      announced = true;
      options.on_frame(t.id, f);
    };
  for (;; ++job.attempt) {
    announced = false;
    clearTrialDir(dir);
    const WorkerEnd end = worker.run(job, frames);
    switch (end.how) {
      case WorkerEnd::How::Result:
        return end.result;
      case WorkerEnd::How::StorageFailed:
        throw StorageError(end.message);
      case WorkerEnd::How::TimedOut:
        return endedWithout(t, dir, Outcome::Timeout,
                            "stopped by the campaign's watchdog after " + seconds(job.timeout) + " s without a result");
      case WorkerEnd::How::Crashed:
        // A process that had run trials before died: that may be its own state's doing, not this
        // trial's, so the same attempt runs again in a fresh process, and only a crash there counts
        // (as when every attempt had a process of its own).
        if (end.reused_process) {
          std::cerr << t.id << ": its worker process, reused from earlier trials, was " << end.message
                    << "; running the attempt again in a fresh process\n";
          --job.attempt;  // the loop's ++ gives the same attempt
          continue;
        }
        if (job.attempt < 2) {
          std::cerr << t.id << ": the trial's worker process was " << end.message << "; retrying once\n";
          continue;
        }
        return endedWithout(t, dir, Outcome::Crashed, "the trial's worker process crashed twice (" + end.message + ")");
    }
  }
}

// The trials to run in groups that share an approach (shared_approach.h): those with the same
// object, support, placement, seed and planner settings (its cases, and the engines of an engine
// comparison), each group in the planned order of its first trial. A thread runs a group one trial
// after another in its worker process, which perceives and plans once for the group. With fewer
// groups than two per thread, keeping the threads busy is worth more (a shared approach saves
// perception and planning, ~15 % of a trial): every trial is a group of its own.
std::vector<std::vector<const PlannedTrial*>> groupsSharingAnApproach(const std::vector<const PlannedTrial*>& trials,
                                                                      int threads) {
  std::vector<std::vector<const PlannedTrial*>> groups;
  std::map<std::string, size_t> group_of;  // key -> index in groups
  for (const PlannedTrial* t : trials) {
    const auto [at, added] = group_of.try_emplace(approachSharingKey(t->config), groups.size());
    if (added) groups.emplace_back();
    groups[at->second].push_back(t);
  }
  if (groups.size() < 2 * static_cast<size_t>(threads)) {
    groups.clear();
    for (const PlannedTrial* t : trials) groups.push_back({t});
  }
  return groups;
}

// The campaign's trials shared by its threads: each takes its next trial from the queue (the rest
// of the group it started, else a new group, else a trial of a group another thread runs;
// trial_queue.h), runs it in its worker processes and records the result. Nothing escapes a
// thread: the first failure (a storage error, no worker could be started) stops every thread from
// taking another trial, and run() rethrows it once all have ended.
class CampaignRun {
 public:
  CampaignRun(const std::vector<const PlannedTrial*>& todo, ResultStore& store, CampaignSummary& summary,
              const std::string& asset_dir, const std::string& out_dir, const CampaignOptions& options)
      : queue_(groupsSharingAnApproach(todo, options.jobs)), store_(store), summary_(summary), asset_dir_(asset_dir),
        out_dir_(out_dir), options_(options) {}

  void run(int threads) {
    if (options_.worker) {
      work();  // on the caller's thread, in the caller's worker
    } else {
      std::vector<std::thread> pool;
      for (int w = 0; w < std::min<int>(threads, static_cast<int>(queue_.trials())); ++w) pool.emplace_back([this] { work(); });
      for (auto& th : pool) th.join();
    }
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  void work() noexcept {
    try {
      std::optional<TrialWorker> own;  // this thread's worker process, kept from trial to trial
      TrialWorker& worker = options_.worker ? *options_.worker : own.emplace(out_dir_, asset_dir_);
      worker.useCampaign(out_dir_);
      TrialQueue::Cursor cursor;
      while (!stop_) {
        const PlannedTrial* t = queue_.take(cursor);
        if (!t) break;
        if (options_.on_trial_start && !options_.on_frame) options_.on_trial_start(t->id);  // else at its first frame
        record(runTrialInWorkers(*t, worker, out_dir_, options_));
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!failure_) failure_ = std::current_exception();
      stop_ = true;
    }
  }

  void record(const TrialResult& result) {
    std::lock_guard<std::mutex> lock(mutex_);
    store_.append(result, trialDir(out_dir_, result.trial));
    if (options_.on_trial_end) options_.on_trial_end(result);
    ++ran_;
    ++summary_.finished;
    if (result.succeeded()) ++summary_.successes;
    if (options_.progress) printProgress(result);
  }

  void printProgress(const TrialResult& result) const {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double eta = elapsed / ran_ * static_cast<double>(queue_.trials() - ran_);
    std::fprintf(stderr, "[%d/%d] %-40s %-18s successes %d, ETA %dm%02ds\n", summary_.finished, summary_.planned,
                 result.trial.c_str(), outcomeName(result.outcome), summary_.successes, int(eta) / 60, int(eta) % 60);
  }

  TrialQueue queue_;  // groups sharing an approach
  ResultStore& store_;
  CampaignSummary& summary_;
  const std::string& asset_dir_;
  const std::string& out_dir_;
  const CampaignOptions& options_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;  // the store, the summary, progress, failure_
  std::exception_ptr failure_;
  int ran_ = 0;
  const std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

// What the user reads when a run stops: the cause, and that nothing finished is lost.
[[noreturn]] void stopCampaign(const std::exception& e) {
  const std::string what = std::string(e.what()) +
                           "; the campaign stopped (every finished trial is kept in results.jsonl; "
                           "run again with --resume once the problem is fixed)";
  if (dynamic_cast<const InputError*>(&e)) throw;
  if (dynamic_cast<const StorageError*>(&e)) throw StorageError(what);
  throw std::runtime_error(what);
}

}  // namespace

CampaignSummary runCampaign(const CampaignConfig& config, const std::string& asset_dir, const std::string& out_dir,
                            const CampaignOptions& options) {
  if (options.jobs < 1 || options.jobs > 64) bad("--jobs", "must be in 1..64");
  if (options.worker && options.jobs != 1) throw std::logic_error("runCampaign: a kept worker runs one trial at a time (jobs 1)");
  const std::vector<PlannedTrial> planned = planTrials(config, asset_dir);
  const std::vector<const PlannedTrial*> trials =
      shardTrials(planned, options.shard.value_or(CampaignShard{}));  // every trial without a shard
  ResultStore store(out_dir);
  json manifest = campaignManifest(config, planned);
  const std::vector<SkippedSupport> skipped = skippedSupports(config, asset_dir);
  manifest["skipped"] = skippedSupportsToJson(skipped);
  if (json heights = campaignDatabaseHeights(planned, asset_dir); !heights.empty()) manifest["database_heights"] = heights;
  if (options.shard) manifest["shard"] = shardToJson(*options.shard, trials);
  store.begin(manifest, options.resume);
  const std::set<std::string> done = store.finishedIds();
  std::vector<const PlannedTrial*> todo;
  for (const PlannedTrial* t : trials)
    if (!done.count(t->id)) todo.push_back(t);
  CampaignSummary summary;
  summary.planned = static_cast<int>(trials.size());
  summary.finished = static_cast<int>(trials.size() - todo.size());
  summary.successes = store.successes();
  if (options.progress)
    std::cerr << "campaign '" << config.name << "'"
              << (options.shard ? ", shard " + options.shard->text() + " of its " + std::to_string(planned.size()) : "")
              << ": " << trials.size() << " trials, " << summary.finished << " already done, " << todo.size()
              << " to run on " << options.jobs << " worker process(es)\n";
  if (options.progress)
    for (const std::string& line : describeSkipped(skipped)) std::cerr << "  skipped, not a distinct mode: " << line << "\n";
  try {
    CampaignRun(todo, store, summary, asset_dir, out_dir, options).run(options.jobs);
  } catch (const std::exception& e) {
    stopCampaign(e);  // no summary: the one from the last complete run (if any) stays
  }
  writeCampaignSummary(out_dir);
  return summary;
}

}  // namespace graspsim
