#include "grasp/campaign/result_store.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include "core/common/error.h"
#include "core/physics/physics_engine.h"
#include "grasp/campaign/campaign.h"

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

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
    out << text;
  }
  fs::rename(tmp, path);
}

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
}

std::vector<json> readResults(const std::string& dir) { return readJsonLines((fs::path(dir) / "results.jsonl").string()); }

std::vector<json> readJsonLines(const std::string& path) {
  std::vector<json> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    try {
      out.push_back(json::parse(line));
    } catch (const json::exception&) {
      // A line torn by a crash while writing: that item is simply done again.
    }
  }
  return out;
}

std::set<std::string> ResultStore::finishedIds() const {
  std::set<std::string> ids;
  for (const auto& r : readResults(dir_)) ids.insert(r.value("trial", ""));
  return ids;
}

int ResultStore::successes() const {
  int k = 0;
  for (const auto& r : readResults(dir_)) k += r.value("outcome", "") == "success";
  return k;
}

void appendJsonLine(const std::string& path, const json& item) {
  // A torn last line (no newline) from a crash is cut first so the new line starts cleanly.
  if (fs::exists(path) && fs::file_size(path) > 0) {
    std::ifstream in(path, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    if (!text.empty() && text.back() != '\n') {
      const auto cut = text.find_last_of('\n');
      fs::resize_file(path, cut == std::string::npos ? 0 : cut + 1);
    }
  }
  const std::string line = item.dump() + "\n";
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw std::runtime_error("cannot open '" + path + "'");
  const bool ok = ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size()) && ::fsync(fd) == 0;
  ::close(fd);
  if (!ok) throw std::runtime_error("cannot append to '" + path + "' (disk full?)");
}

void ResultStore::append(const json& result, const std::string& trial_dir) {
  appendJsonLine((fs::path(dir_) / "results.jsonl").string(), result);
  const std::string id = result.value("trial", "");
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
