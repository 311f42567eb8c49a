#include "grasp/campaign/campaign_merge.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/io/directory_lock.h"
#include "core/io/durable_files.h"
#include "grasp/campaign/campaign.h"
#include "grasp/campaign/campaign_shard.h"
#include "grasp/campaign/result_store.h"
#include "grasp/results/results_file.h"

namespace graspsim {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

[[noreturn]] void refuse(const std::string& where, const std::string& what) { throw InputError(SourceLoc{where, 0}, what); }

// One shard directory as found on disk.
struct ShardDir {
  std::string dir;
  json manifest;
  CampaignShard shard;
  std::vector<std::string> trial_ids;  // the shard's trials as its manifest lists them
  std::vector<TrialResult> results;    // results.jsonl
};

json readShardManifest(const std::string& dir) {
  const std::string path = (fs::path(dir) / "manifest.json").string();
  std::ifstream in(path);
  if (!in) refuse(dir, "not a campaign directory (no manifest.json)");
  json m;
  try {
    m = json::parse(in);
  } catch (const json::exception&) {
    refuse(path, "corrupt manifest");
  }
  if (!m.is_object() || m.value("format", "") != "graspsim-campaign" || !m.value("trials", json()).is_array())
    refuse(path, "not a graspsim campaign manifest");
  if (!m.contains("shard")) refuse(dir, "is not a shard: its campaign was run without --shard");
  return m;
}

ShardDir readShard(const std::string& dir) {
  ShardDir s{dir, readShardManifest(dir), {}, {}, {}};
  const std::string where = (fs::path(dir) / "manifest.json").string();
  s.shard = shardFromJson(s.manifest["shard"], where);
  for (const json& id : s.manifest["shard"]["trials"]) {
    if (!id.is_string()) refuse(where, "shard.trials: expected trial ids");
    s.trial_ids.push_back(id.get<std::string>());
  }
  const ResultsFile file = readCampaignResults(dir);
  if (!file.torn_last_line.empty()) refuse(dir, file.torn_last_line + "; resume the shard to finish it");
  s.results = file.results;
  return s;
}

std::vector<std::string> plannedIds(const json& manifest) {
  std::vector<std::string> ids;
  for (const json& t : manifest["trials"]) ids.push_back(t.value("id", ""));
  return ids;
}

void checkSameCampaign(const ShardDir& first, const ShardDir& s) {
  for (const char* key : {"campaign", "trials", "trial_physics", "skipped", "engine"})
    if (first.manifest.value(key, json()) != s.manifest.value(key, json()))
      refuse(s.dir, "is a shard of a different campaign than '" + first.dir + "' (manifest.json's \"" + key +
                        "\" differs); merge the shards of one campaign only");
  if (s.shard.count != first.shard.count)
    refuse(s.dir, "is shard " + s.shard.text() + " but '" + first.dir + "' is shard " + first.shard.text() +
                      ": the shards of one split share N");
}

void checkEachShardOnce(const std::vector<ShardDir>& shards) {
  std::map<int, const ShardDir*> by_index;
  for (const ShardDir& s : shards) {
    const auto [it, fresh] = by_index.emplace(s.shard.index, &s);
    if (!fresh)
      refuse(s.dir, "is shard " + s.shard.text() + ", as is '" + it->second->dir + "': their trials overlap; give each shard once");
  }
  const int count = shards.front().shard.count;
  std::string missing;
  int n_missing = 0;
  for (int i = 1; i <= count; ++i)
    if (!by_index.count(i) && ++n_missing <= 5) missing += (missing.empty() ? "" : ", ") + CampaignShard{i, count}.text();
  if (n_missing > 0)
    refuse("merge", std::to_string(n_missing) + " of the " + std::to_string(count) + " shards missing (" + missing +
                        (n_missing > 5 ? ", ..." : "") + "): every shard's directory is needed for the whole campaign");
}

// Exactly its share of the planned trials, each with one result line.
void checkShardComplete(const ShardDir& s, const std::vector<std::string>& planned) {
  std::vector<std::string> expected;
  for (size_t k = 0; k < planned.size(); ++k)
    if (s.shard.holds(k)) expected.push_back(planned[k]);
  if (expected != s.trial_ids)
    refuse(s.dir, "its manifest's shard.trials are not shard " + s.shard.text() + " of the planned trials");
  const std::set<std::string> mine(s.trial_ids.begin(), s.trial_ids.end());
  std::set<std::string> seen;
  for (const TrialResult& r : s.results) {
    if (!mine.count(r.trial)) refuse(s.dir, "results.jsonl holds trial '" + r.trial + "', which is not in shard " + s.shard.text());
    if (!seen.insert(r.trial).second) refuse(s.dir, "results.jsonl holds trial '" + r.trial + "' twice");
  }
  for (const std::string& id : s.trial_ids)
    if (!seen.count(id))
      refuse(s.dir, "shard " + s.shard.text() + " is unfinished: no result for " + std::to_string(mine.size() - seen.size()) +
                        " of its " + std::to_string(mine.size()) + " trials (e.g. '" + id +
                        "'); finish it with `graspsim run CAMPAIGN --shard " + s.shard.text() + " --out " + s.dir + " --resume`");
}

void checkOutFree(const std::string& out, const std::vector<ShardDir>& shards) {
  std::error_code ec;
  if (fs::exists(fs::path(out) / "manifest.json", ec) || fs::exists(fs::path(out) / "results.jsonl", ec))
    refuse(out, "already holds a campaign; merge into a new directory");
  for (const ShardDir& s : shards)
    if (fs::equivalent(out, s.dir, ec)) refuse(out, "is one of the shards; merge into a new directory");
}

// trials/<id>/ of a shard into the merged directory: hard links (the files are never written in
// place again: a re-run clears the folder and writes new files), copies across file systems.
void copyTrialFolder(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (!fs::exists(from, ec)) return;  // a trial that failed before it had a folder
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::create_hard_links, ec);
  if (ec) {
    fs::remove_all(to, ec);
    fs::copy(from, to, fs::copy_options::recursive, ec);
  }
  if (ec) throw StorageError("cannot copy '" + from.string() + "' to '" + to.string() + "': " + ec.message());
  syncFilesIn(to.string());
}

// The unsharded campaign's manifest, and where it was merged from.
json mergedManifest(const std::vector<ShardDir>& shards) {
  json manifest = shards.front().manifest;
  manifest.erase("shard");
  json from = json::array();
  for (const ShardDir& s : shards)
    from.push_back({{"dir", fs::absolute(s.dir).lexically_normal().string()}, {"shard", s.shard.text()},
                    {"build", s.manifest.value("build", json())}});
  manifest["merged_from"] = from;
  return manifest;
}

MergeSummary writeMerged(const std::vector<ShardDir>& shards, const std::vector<std::string>& planned,
                         const std::string& out) {
  std::map<std::string, std::pair<const TrialResult*, const ShardDir*>> by_id;
  for (const ShardDir& s : shards)
    for (const TrialResult& r : s.results) by_id[r.trial] = {&r, &s};
  ResultStore store(out);
  store.begin(mergedManifest(shards), false);
  MergeSummary summary{static_cast<int>(shards.size()), 0, 0};
  for (const std::string& id : planned) {
    const auto& [result, shard] = by_id.at(id);
    const fs::path trial_dir = fs::path(out) / "trials" / id;
    copyTrialFolder(fs::path(shard->dir) / "trials" / id, trial_dir);
    store.append(*result, trial_dir.string());
    ++summary.trials;
    summary.successes += result->succeeded();
  }
  writeCampaignSummary(out);
  return summary;
}

}  // namespace

MergeSummary mergeCampaignShards(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  if (shard_dirs.empty()) refuse("merge", "no shard directories given");
  std::vector<std::unique_ptr<DirectoryLock>> locks;  // no run writes a shard while it is read
  std::vector<ShardDir> shards;
  std::set<fs::path> given;
  for (const std::string& dir : shard_dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) refuse(dir, "no such shard directory");
    if (!given.insert(fs::canonical(dir, ec)).second) refuse(dir, "given twice; give each shard once");
    locks.push_back(std::make_unique<DirectoryLock>(dir));
    shards.push_back(readShard(dir));
  }
  for (const ShardDir& s : shards) checkSameCampaign(shards.front(), s);
  checkEachShardOnce(shards);
  std::sort(shards.begin(), shards.end(), [](const ShardDir& a, const ShardDir& b) { return a.shard.index < b.shard.index; });
  const std::vector<std::string> planned = plannedIds(shards.front().manifest);
  for (const ShardDir& s : shards) checkShardComplete(s, planned);
  checkOutFree(out_dir, shards);
  return writeMerged(shards, planned, out_dir);
}

}  // namespace graspsim
