#include "grasp/campaign/campaign.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "core/physics/physics_engine.h"
#include "core/io/config_file.h"
#include "grasp/campaign/result_store.h"
#include "grasp/control/control_json.h"
#include "grasp/planning/plan_json.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {
[[noreturn]] void bad(const std::string& where, const std::string& what) { throw InputError(SourceLoc{where, 0}, what); }

// A list of T. Numbers are checked, not converted: 0.5, true, -1 or 2^40 where an int (or an
// unsigned seed) is expected are errors naming the entry.
template <class T>
std::vector<T> listOf(const json& j, const std::string& where, const char* key) {
  if (!j.is_array()) bad(where, std::string(key) + ": expected a list");
  std::vector<T> out;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string at = std::string(key) + "[" + std::to_string(i) + "]";
    if constexpr (std::is_same_v<T, std::string>) {
      if (!j[i].is_string()) bad(where, at + ": expected a string");
      out.push_back(j[i].get<std::string>());
    } else if constexpr (std::is_unsigned_v<T>) {
      if (!j[i].is_number_unsigned()) bad(where, at + ": expected a whole number >= 0");
      out.push_back(j[i].get<T>());
    } else {
      if (!j[i].is_number_integer() || j[i].get<std::int64_t>() < std::numeric_limits<T>::min() ||
          j[i].get<std::int64_t>() > std::numeric_limits<T>::max())
        bad(where, at + ": expected a whole number");
      out.push_back(j[i].get<T>());
    }
  }
  return out;
}

void applyTrialOverrides(const json& j, TrialConfig& c, const std::string& where) {
  const std::map<std::string, double*> fields = {{"lift_height", &c.lift_height},   {"lift_speed", &c.lift_speed},
                                                 {"hold_time", &c.hold_time},       {"slip_threshold", &c.slip_threshold},
                                                 {"approach_speed", &c.approach_speed}, {"control_period", &c.control_period},
                                                 {"record_rate", &c.record_rate},   {"wall_timeout", &c.wall_timeout},
                                                 {"dt", &c.physics.dt},             {"contact_stiffness", &c.physics.contact.stiffness}};
  for (const auto& [key, value] : j.items()) {
    auto it = fields.find(key);
    if (it == fields.end()) bad(where, "trial: unknown field '" + key + "'");
    if (!value.is_number()) bad(where, "trial." + key + ": expected a number");
    *it->second = value.get<double>();
  }
}
}  // namespace

CampaignConfig campaignFromJson(const json& j, const std::string& where) {
  if (!j.is_object()) bad(where, "a campaign is an object (JSON or YAML mapping)");
  CampaignConfig c;
  const std::set<std::string> known = {"name", "objects", "supports", "cases", "seeds", "engine",
                                       "trial", "planner", "control", "reports"};
  for (const auto& [key, value] : j.items())
    if (!known.count(key)) bad(where, "unknown field '" + key + "'");
  auto text = [&](const char* key, std::string& out) {
    if (!j.contains(key)) return;
    if (!j[key].is_string()) bad(where, std::string(key) + ": expected a string");
    out = j[key].get<std::string>();
  };
  auto object = [&](const char* key, json& out) {
    if (!j.contains(key)) return;
    if (!j[key].is_object()) bad(where, std::string(key) + ": expected an object (key: value pairs)");
    out = j[key];
  };
  text("name", c.name);
  text("engine", c.engine);
  if (j.contains("objects")) c.objects = listOf<std::string>(j["objects"], where, "objects");
  if (j.contains("supports")) c.supports = listOf<int>(j["supports"], where, "supports");
  if (j.contains("cases")) c.cases = listOf<int>(j["cases"], where, "cases");
  if (j.contains("seeds")) c.seeds = listOf<uint64_t>(j["seeds"], where, "seeds");
  object("trial", c.trial);
  object("planner", c.planner);
  object("control", c.control);
  if (j.contains("reports")) {
    if (!j["reports"].is_boolean()) bad(where, "reports: expected true or false");
    c.write_reports = j["reports"].get<bool>();
  }
  validateCampaign(c, where);
  return c;
}

void validateCampaign(const CampaignConfig& c, const std::string& where) {
  if (c.supports.empty() || c.cases.empty() || c.seeds.empty()) bad(where, "supports, cases and seeds must not be empty");
  for (int s : c.supports)
    if (s < 0 || s > 20) bad(where, "supports: each must be in 0..20");
  bool custom = false;
  for (int k : c.cases) {
    if (k < 0 || k > 2) bad(where, "cases: each must be 1, 2, or 0 (the weights of `control`)");
    custom = custom || k == 0;
  }
  for (const char* w : {"b1", "b2", "b3"})
    if (c.control.contains(w) && !custom)
      bad(where, std::string("control.") + w + ": the weights apply to case 0 only (cases 1 and 2 fix them); add 0 to cases");
  TactileControlParams probe;
  controlParamsFromJson(c.control, probe, where);
  probe.validate();
}

CampaignConfig loadCampaign(const std::string& path) { return campaignFromJson(readConfigFile(path), path); }

json campaignToJson(const CampaignConfig& c) {
  return {{"name", c.name},   {"objects", c.objects}, {"supports", c.supports}, {"cases", c.cases},
          {"seeds", c.seeds}, {"engine", c.engine},   {"trial", c.trial},       {"planner", c.planner},
          {"control", c.control}, {"reports", c.write_reports}};
}

std::vector<PlannedTrial> planTrials(const CampaignConfig& c, const std::string& asset_dir) {
  const auto engines = availableEngines();
  if (std::find(engines.begin(), engines.end(), c.engine) == engines.end())
    bad("engine", "unknown physics engine '" + c.engine + "'");
  const std::vector<std::string> objects = c.objects.empty() ? databaseObjects(asset_dir) : c.objects;
  const auto known = databaseObjects(asset_dir);
  std::vector<PlannedTrial> out;
  for (const auto& object : objects) {
    if (std::find(known.begin(), known.end(), object) == known.end()) bad("objects", "no database object '" + object + "'");
    for (int support : c.supports)
      for (int case_id : c.cases)
        for (uint64_t seed : c.seeds) {
          PlannedTrial t;
          t.config.object.name = object;
          t.config.support = support;
          t.config.case_id = case_id;
          t.config.engine = c.engine;
          t.config.seed = seed;
          t.config.planner.threads = 1;  // the campaign's workers use the cores
          applyTrialOverrides(c.trial, t.config, "campaign trial");
          controlParamsFromJson(c.control, t.config.control, "campaign control");
          t.config.applyCase();
          if (!c.planner.empty()) plannerConfigFromJson(c.planner, t.config.planner, "campaign planner");
          t.config.write_report = c.write_reports;
          t.id = t.config.defaultId();
          t.config.id = t.id;
          t.config.validate();
          out.push_back(t);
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
  const json manifest = campaignManifest(config, trials);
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
