#include "grasp/campaign/campaign.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <thread>

#include "core/physics/physics_engine.h"
#include "core/io/config_file.h"
#include "core/io/strict_json.h"
#include "grasp/campaign/campaign_modes.h"
#include "grasp/campaign/result_store.h"
#include "grasp/control/control_json.h"
#include "grasp/planning/plan_json.h"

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
  c.engine = r.string("engine", c.engine);
  c.placements = readPlacements(r, c.placements);
  // Kept as given (the manifest records them); validateCampaign checks them against their readers.
  for (auto [key, overrides] : {std::pair{"trial", &c.trial}, {"planner", &c.planner}, {"control", &c.control}})
    if (r.has(key)) *overrides = r.object(key).value();
  c.write_reports = r.boolean("reports", c.write_reports);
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
          {"seeds", c.seeds}, {"engine", c.engine},   {"trial", c.trial},       {"planner", c.planner},
          {"control", c.control}, {"reports", c.write_reports}};
  // Written only when it is not the single centred placement, so the manifests of campaigns from
  // before placements (and their --resume) stay as they were.
  const PlacementSampling single;
  if (placementsToJson(c.placements) != placementsToJson(single)) j["placements"] = placementsToJson(c.placements);
  return j;
}

namespace {
// One trial of the campaign with its overrides applied and its id.
PlannedTrial plannedTrial(const CampaignConfig& c, const std::string& object, int support, int placement, int case_id,
                          uint64_t seed) {
  PlannedTrial t{"", trialBase()};
  t.config.object.name = object;
  t.config.support = support;
  t.config.sampling = c.placements;  // drawn in the trial, from (seed, object, index) alone
  t.config.placement.index = placement;
  t.config.case_id = case_id;
  t.config.engine = c.engine;
  t.config.seed = seed;
  readTrialOverrides(c.trial, t.config, FieldPath("campaign", "trial"));
  controlParamsFromJson(c.control, t.config.control, FieldPath("campaign", "control"));
  t.config.applyCase();
  plannerConfigFromJson(c.planner, t.config.planner, FieldPath("campaign", "planner"));
  t.config.write_report = c.write_reports;
  t.id = t.config.defaultId();
  t.config.id = t.id;
  t.config.validate();
  return t;
}
}  // namespace

std::vector<PlannedTrial> planTrials(const CampaignConfig& c, const std::string& asset_dir) {
  const auto engines = availableEngines();
  if (std::find(engines.begin(), engines.end(), c.engine) == engines.end())
    bad("engine", "unknown physics engine '" + c.engine + "'");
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
          for (uint64_t seed : c.seeds) out.push_back(plannedTrial(c, object, support, placement, case_id, seed));
    }
  }
  return out;
}

namespace {

// One planned trial; an exception ends it as `invalid` (a refused config or object) or `crashed`.
TrialResult runPlannedTrial(const PlannedTrial& t, const std::string& asset_dir, const std::string& dir,
                            const CampaignOptions& options) {
  try {
    TrialConfig config = t.config;
    config.on_frame = options.on_frame;
    return runTrial(config, asset_dir, dir);
  } catch (const std::exception& e) {
    TrialConfig config = t.config;
    config.applyCase();
    TrialResult r = resultIdentity(config);
    r.outcome = dynamic_cast<const InputError*>(&e) ? Outcome::Invalid : Outcome::Crashed;
    r.detail = e.what();
    return r;
  }
}

}  // namespace

CampaignSummary runCampaign(const CampaignConfig& config, const std::string& asset_dir, const std::string& out_dir,
                            const CampaignOptions& options) {
  if (options.jobs < 1 || options.jobs > 64) bad("--jobs", "must be in 1..64");
  const std::vector<PlannedTrial> trials = planTrials(config, asset_dir);
  ResultStore store(out_dir);
  json manifest = campaignManifest(config, trials);
  const std::vector<SkippedSupport> skipped = skippedSupports(config, asset_dir);
  manifest["skipped"] = skippedSupportsToJson(skipped);
  store.begin(manifest, options.resume);
  std::set<std::string> done = store.finishedIds();

  std::vector<const PlannedTrial*> todo;
  for (const auto& t : trials)
    if (!done.count(t.id)) todo.push_back(&t);
  CampaignSummary summary;
  summary.planned = static_cast<int>(trials.size());
  summary.finished = static_cast<int>(trials.size() - todo.size());
  summary.successes = store.successes();
  if (options.progress)
    std::cerr << "campaign '" << config.name << "': " << trials.size() << " trials, " << summary.finished
              << " already done, " << todo.size() << " to run on " << options.jobs << " worker(s)\n";
  if (options.progress)
    for (const std::string& line : describeSkipped(skipped)) std::cerr << "  skipped, not a distinct mode: " << line << "\n";

  std::atomic<size_t> next{0};
  std::mutex mutex;  // results, progress
  const auto t0 = std::chrono::steady_clock::now();
  int ran = 0;
  auto worker = [&] {
    for (size_t i = next++; i < todo.size(); i = next++) {
      const PlannedTrial& t = *todo[i];
      const std::string dir = (fs::path(out_dir) / "trials" / t.id).string();
      std::error_code ec;
      fs::remove_all(dir, ec);  // a trial that was in flight when a previous run died starts over
      if (options.on_trial_start) options.on_trial_start(t.id);
      const TrialResult result = runPlannedTrial(t, asset_dir, dir, options);
      std::lock_guard<std::mutex> lock(mutex);
      store.append(result, dir);
      if (options.on_trial_end) options.on_trial_end(result);
      ++ran;
      ++summary.finished;
      if (result.succeeded()) ++summary.successes;
      if (options.progress) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double eta = elapsed / ran * (todo.size() - ran);
        std::fprintf(stderr, "[%d/%d] %-40s %-18s successes %d, ETA %dm%02ds\n", summary.finished, summary.planned,
                     t.id.c_str(), outcomeName(result.outcome), summary.successes, int(eta) / 60, int(eta) % 60);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < std::min<int>(options.jobs, static_cast<int>(todo.size())); ++w) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  writeCampaignSummary(out_dir);
  return summary;
}

}  // namespace graspsim
