#include "viewer/server/result_directory.h"

#include <cctype>
#include <filesystem>
#include <fstream>

#include "core/common/error.h"
#include "grasp/results/result_json.h"
#include "grasp/results/results_file.h"

namespace graspsim::viewer {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {
const std::map<std::string, std::string>& roleFiles() {
  static const std::map<std::string, std::string> files = {
      {"result", "result.json"},     {"plan", "plan.json"},   {"recording", "recording.gsrec"},
      {"scene", "scene.xml"},        {"report", "report.png"}, {"camera", "camera.png"}};
  return files;
}

bool isRegularFile(const fs::path& p) {
  std::error_code ec;
  const fs::file_status s = fs::symlink_status(p, ec);
  return !ec && fs::is_regular_file(s);
}
}  // namespace

json readJsonOrNull(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return nullptr;
  }
}

std::optional<TrialResult> readResultOrNothing(const std::string& path) {
  const json j = readJsonOrNull(path);
  if (j.is_null()) return std::nullopt;
  try {
    return resultFromJson(j, path);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

ResultDirectory::ResultDirectory(std::string dir, Layout layout, std::string trial_id) : trial_id_(std::move(trial_id)) {
  std::error_code ec;
  const fs::path p = fs::canonical(dir, ec);
  if (ec || !fs::is_directory(p)) throw InputError(SourceLoc{dir, 0}, "not a directory");
  root_ = p.string();
  campaign_ = layout == Layout::Campaign ||
              (layout == Layout::Detect && (fs::exists(p / "manifest.json") || fs::exists(p / "results.jsonl")));
  if (layout == Layout::Detect && !campaign_ && !fs::exists(p / "result.json") && !fs::exists(p / "recording.gsrec"))
    throw InputError(SourceLoc{dir, 0},
                     "neither a campaign directory (manifest.json, results.jsonl) nor a trial directory (result.json)");
}

std::string ResultDirectory::name() const { return fs::path(root_).filename().string(); }

bool ResultDirectory::validId(const std::string& id) {
  if (id.empty() || id.size() > 200 || id[0] == '.') return false;
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

json ResultDirectory::campaign() const {
  const fs::path p(root_);
  return {{"kind", campaign_ ? "campaign" : "trial"},
          {"name", name()},
          {"manifest", campaign_ ? readJsonOrNull((p / "manifest.json").string()) : json(nullptr)},
          {"summary", campaign_ ? readJsonOrNull((p / "summary.json").string()) : json(nullptr)}};
}

std::vector<TrialResult> ResultDirectory::finishedTrials() const {
  if (campaign_) return readCampaignResults(root_).results;
  if (auto r = readResultOrNothing((fs::path(root_) / "result.json").string())) return {*r};
  return {};
}

std::optional<std::string> ResultDirectory::trialDir(const std::string& id) const {
  if (!validId(id)) return std::nullopt;
  if (!campaign_) {
    // The single trial is known by the id in its result.json (or its folder name).
    const auto r = readResultOrNothing((fs::path(root_) / "result.json").string());
    const std::string own = r ? r->trial : trial_id_.empty() ? name() : trial_id_;
    return id == own ? std::optional<std::string>(root_) : std::nullopt;
  }
  const fs::path trials = fs::path(root_) / "trials";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(trials, ec))
    if (entry.path().filename().string() == id && entry.is_directory() && !entry.is_symlink()) return entry.path().string();
  return std::nullopt;
}

std::optional<std::string> ResultDirectory::trialFile(const std::string& id, const std::string& role) const {
  auto it = roleFiles().find(role);
  if (it == roleFiles().end()) return std::nullopt;
  const auto dir = trialDir(id);
  if (!dir) return std::nullopt;
  const fs::path f = fs::path(*dir) / it->second;
  if (!isRegularFile(f)) return std::nullopt;
  return f.string();
}

}  // namespace graspsim::viewer
