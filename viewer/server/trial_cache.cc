#include "viewer/server/trial_cache.h"

#include <algorithm>

#include "core/common/error.h"

namespace graspsim::viewer {

namespace fs = std::filesystem;

TrialCache::TrialCache(const ResultDirectory& results, const std::vector<std::string>& scene_dirs) : results_(results) {
  for (const std::string& dir : scene_dirs) scene_load_.allowed_dirs.push_back(dir);
}

bool TrialCache::get(const std::string& id, std::shared_ptr<const Recording>& rec, SceneModelPtr* model) {
  const auto path = results_.trialFile(id, "recording");
  if (!path) return false;
  Entry entry;
  entry.path = *path;
  std::error_code ec;
  entry.size = fs::file_size(*path, ec);
  entry.mtime = fs::last_write_time(*path, ec);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(id);
    if (it != entries_.end()) {
      const Entry& old = it->second;
      if (old.path == entry.path && old.size == entry.size && old.mtime == entry.mtime) entry.recording = old.recording;
      entry.model = old.model;
    }
  }
  // Parsing happens outside the lock: a running trial's recording changes with every frame, and
  // one request re-reading it must not hold up the others.
  if (!entry.recording) entry.recording = std::make_shared<const Recording>(readRecording(*path));
  if (model && !entry.model) {
    const auto scene = results_.trialFile(id, "scene");
    if (!scene) throw InputError(SourceLoc{id, 0}, "the trial has no scene.xml");
    entry.model = loadScene(*scene, scene_load_);
  }
  store(id, entry);
  rec = entry.recording;
  if (model) *model = entry.model;
  return true;
}

void TrialCache::store(const std::string& id, const Entry& entry) {
  std::lock_guard<std::mutex> lock(mutex_);
  Entry& e = entries_[id];
  e.recording = entry.recording;
  e.path = entry.path;
  e.size = entry.size;
  e.mtime = entry.mtime;
  if (entry.model) e.model = entry.model;
  e.used = ++clock_;
  while (entries_.size() > kCachedTrials) {
    auto oldest = std::min_element(entries_.begin(), entries_.end(),
                                   [](const auto& a, const auto& b) { return a.second.used < b.second.used; });
    entries_.erase(oldest);
  }
}

}  // namespace graspsim::viewer
