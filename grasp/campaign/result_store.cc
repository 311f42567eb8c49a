#include "grasp/campaign/result_store.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "core/common/error.h"
#include "core/io/directory_lock.h"
#include "core/io/durable_files.h"
#include "core/physics/physics_engine.h"
#include "grasp/campaign/campaign.h"
#include "grasp/results/result_json.h"
#include "grasp/results/results_file.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The physics step and solver iterations the trials run with, as this build sets them (kTrialDt
// unless the campaign overrides it): recorded so that --resume and merge never mix trials stepped
// differently, e.g. finished by a build with another default step. One entry per distinct value.
json trialPhysicsJson(const std::vector<PlannedTrial>& trials) {
  json out = json::array();
  for (const PlannedTrial& t : trials) {
    const json p = {{"dt", t.config.physics.dt}, {"solver_iterations", t.config.physics.solver_iterations}};
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  }
  return out;
}

}  // namespace

json campaignManifest(const CampaignConfig& config, const std::vector<PlannedTrial>& trials) {
  json planned = json::array();
  for (const auto& t : trials) {
    planned.push_back({{"id", t.id}, {"object", t.config.object.label()}, {"support", t.config.support},
                       {"case", t.config.case_id}, {"seed", t.config.seed}});
    // Each trial's engine only with several (one engine's manifests stay as they were, for --resume).
    if (config.engines.size() > 1) planned.back()["engine"] = t.config.engine;
  }
  return {{"format", "graspsim-campaign"},
          {"version", 1},
          {"campaign", campaignToJson(config)},
          {"trials", planned},
          {"trial_physics", trialPhysicsJson(trials)},
          {"engine", enginesLabel(config)},
          {"engines_available", availableEngines()},
          {"build", {{"compiler", __VERSION__}, {"graspsim", "0.1.0"}}}};
}

bool runsAgainOnResume(Outcome outcome) {
  return outcome == Outcome::Crashed || outcome == Outcome::Timeout || outcome == Outcome::Invalid;
}

namespace {

void createDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw StorageError("cannot create '" + dir.string() + "': " + ec.message());
}

// "shard 2/3 of the campaign" or "the whole campaign", from a manifest.
std::string shardName(const json& manifest) {
  const json shard = manifest.value("shard", json());
  if (!shard.is_object()) return "the whole campaign";
  return "shard " + std::to_string(shard.value("index", 0)) + "/" + std::to_string(shard.value("count", 0)) + " of the campaign";
}

// With resume, the manifest already there must be this campaign's (and the same shard of it), and
// the results it holds stepped as this build steps trials. Returns false when that manifest does
// not say how its trials were stepped (an older graspsim's): the rewritten one must not say either.
bool checkSameCampaign(const fs::path& manifest_path, const json& manifest, bool has_results) {
  std::ifstream in(manifest_path);
  json old;
  try {
    in >> old;
  } catch (const json::exception&) {
    throw InputError(SourceLoc{manifest_path.string(), 0}, "corrupt manifest; cannot resume");
  }
  if (old.value("trials", json()) != manifest["trials"] || old.value("campaign", json()) != manifest["campaign"])
    throw InputError(SourceLoc{manifest_path.string(), 0}, "is a different campaign (trials or settings differ); cannot resume");
  if (old.value("shard", json()) != manifest.value("shard", json()))
    throw InputError(SourceLoc{manifest_path.string(), 0},
                     "holds " + shardName(old) + ", this run is " + shardName(manifest) + "; cannot resume");
  const json old_physics = old.value("trial_physics", json()), physics = manifest.value("trial_physics", json());
  if (!has_results) return true;  // nothing stepped yet: this run decides
  if (old_physics.is_null()) {
    std::cerr << "warning: " << manifest_path.string()
              << " does not record the trials' physics step (written by an older graspsim): the trials finished "
                 "before may have been stepped otherwise than the ones this run adds ("
              << physics.dump() << ")\n";
    return false;
  }
  if (old_physics != physics)
    throw InputError(SourceLoc{manifest_path.string(), 0},
                     "its trials were stepped with " + old_physics.dump() + ", this build steps them with " +
                         physics.dump() + "; cannot resume (run the campaign into a new directory)");
  return true;
}

// results.jsonl holding exactly `kept`, replaced atomically.
void rewriteResults(const std::string& path, const std::vector<TrialResult>& kept) {
  std::string text;
  for (const TrialResult& r : kept) text += resultToJson(r).dump() + "\n";
  writeFileAtomically(path, text);
}

}  // namespace

ResultStore::ResultStore(std::string dir) : dir_(std::move(dir)) {}
ResultStore::~ResultStore() = default;

void ResultStore::begin(const json& manifest, bool resume) {
  createDirectory(dir_);
  lock_ = std::make_unique<DirectoryLock>(dir_);  // before anything in it is read or changed
  for (const char* sub : {"trials", "reports", "recordings"}) createDirectory(fs::path(dir_) / sub);
  const fs::path manifest_path = fs::path(dir_) / "manifest.json";
  const std::string results_path = (fs::path(dir_) / "results.jsonl").string();
  std::error_code ec;
  const bool has_results = fs::exists(results_path, ec) && fs::file_size(results_path, ec) > 0;
  if (has_results && !resume)
    throw InputError(SourceLoc{dir_, 0}, "already holds campaign results; use --resume to continue it, or another --out");
  json written = manifest;
  if (resume && fs::exists(manifest_path, ec) && !checkSameCampaign(manifest_path, manifest, has_results))
    written.erase("trial_physics");  // still unknown for the trials already there
  writeFileAtomically(manifest_path.string(), written.dump(2) + "\n");
  const ResultsFile file = readCampaignResults(dir_);
  if (!file.torn_last_line.empty()) std::cerr << file.torn_last_line << "; that trial runs again\n";
  existing_.clear();
  std::copy_if(file.results.begin(), file.results.end(), std::back_inserter(existing_),
               [](const TrialResult& r) { return !runsAgainOnResume(r.outcome); });
  if (existing_.size() < file.results.size()) {
    std::cerr << dir_ << ": " << file.results.size() - existing_.size()
              << " crashed, timed-out or invalid trial(s) run again\n";
    rewriteResults(results_path, existing_);
  }
}

std::set<std::string> ResultStore::finishedIds() const {
  std::set<std::string> ids;
  for (const TrialResult& r : existing_) ids.insert(r.trial);
  return ids;
}

int ResultStore::successes() const {
  int k = 0;
  for (const TrialResult& r : existing_) k += r.succeeded();
  return k;
}

void ResultStore::append(const TrialResult& result, const std::string& trial_dir) {
  // The links first, so a result line never names a report or recording that is not there.
  const std::string& id = result.trial;
  for (auto [src, dst] : {std::pair{fs::path(trial_dir) / "report.png", fs::path(dir_) / "reports" / (id + ".png")},
                          {fs::path(trial_dir) / "recording.gsrec", fs::path(dir_) / "recordings" / (id + ".gsrec")}}) {
    std::error_code ec;
    if (!fs::exists(src, ec)) continue;
    fs::remove(dst, ec);
    fs::create_hard_link(src, dst, ec);
    if (ec) fs::copy_file(src, dst, fs::copy_options::overwrite_existing, ec);
    if (ec) throw StorageError("cannot link '" + src.string() + "' as '" + dst.string() + "': " + ec.message());
    syncDirectory(dst.parent_path().string());
  }
  appendJsonLine((fs::path(dir_) / "results.jsonl").string(), resultToJson(result));
}

}  // namespace graspsim
