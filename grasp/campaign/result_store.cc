#include "grasp/campaign/result_store.h"

#include <iostream>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/error.h"
#include "core/physics/physics_engine.h"
#include "core/io/durable_files.h"
#include "grasp/campaign/campaign.h"
#include "grasp/results/result_json.h"
#include "grasp/results/results_file.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

json campaignManifest(const CampaignConfig& config, const std::vector<PlannedTrial>& trials) {
  json planned = json::array();
  for (const auto& t : trials)
    planned.push_back({{"id", t.id}, {"object", t.config.object.label()}, {"support", t.config.support},
                       {"case", t.config.case_id}, {"seed", t.config.seed}});
  return {{"format", "graspsim-campaign"},
          {"version", 1},
          {"campaign", campaignToJson(config)},
          {"trials", planned},
          {"engine", config.engine},
          {"engines_available", availableEngines()},
          {"build", {{"compiler", __VERSION__}, {"graspsim", "0.1.0"}}}};
}

ResultStore::ResultStore(std::string dir) : dir_(std::move(dir)) {}

void ResultStore::begin(const json& manifest, bool resume) {
  fs::create_directories(fs::path(dir_) / "trials");
  fs::create_directories(fs::path(dir_) / "reports");
  fs::create_directories(fs::path(dir_) / "recordings");
  const fs::path manifest_path = fs::path(dir_) / "manifest.json";
  const bool has_results = fs::exists(fs::path(dir_) / "results.jsonl") && fs::file_size(fs::path(dir_) / "results.jsonl") > 0;
  if (has_results && !resume)
    throw InputError(SourceLoc{dir_, 0}, "already holds campaign results; use --resume to continue it, or another --out");
  if (resume && fs::exists(manifest_path)) {
    std::ifstream in(manifest_path);
    json old;
    try {
      in >> old;
    } catch (const json::exception&) {
      throw InputError(SourceLoc{manifest_path.string(), 0}, "corrupt manifest; cannot resume");
    }
    if (old.value("trials", json()) != manifest["trials"] || old.value("campaign", json()) != manifest["campaign"])
      throw InputError(SourceLoc{manifest_path.string(), 0}, "is a different campaign (trials or settings differ); cannot resume");
  }
  writeFileAtomically(manifest_path.string(), manifest.dump(2) + "\n");
  const ResultsFile file = readCampaignResults(dir_);
  if (!file.torn_last_line.empty()) std::cerr << file.torn_last_line << "; that trial runs again\n";
  existing_ = file.results;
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
  appendJsonLine((fs::path(dir_) / "results.jsonl").string(), resultToJson(result));
  const std::string& id = result.trial;
  std::error_code ec;
  for (auto [src, dst] : {std::pair{fs::path(trial_dir) / "report.png", fs::path(dir_) / "reports" / (id + ".png")},
                          {fs::path(trial_dir) / "recording.gsrec", fs::path(dir_) / "recordings" / (id + ".gsrec")}}) {
    if (!fs::exists(src)) continue;
    fs::remove(dst, ec);
    fs::create_hard_link(src, dst, ec);
    if (ec) fs::copy_file(src, dst, fs::copy_options::overwrite_existing, ec);
  }
}

}  // namespace graspsim
