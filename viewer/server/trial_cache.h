// The recordings and scene models of the trials the viewer was last asked about, so that a page
// loading a trial's frames in chunks parses its recording once. A recording is re-read when its
// file changed (a running trial's grows with every frame). Thread-safe.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "core/io/scene_xml.h"
#include "core/scene/model.h"
#include "core/sim/recording.h"
#include "viewer/server/result_directory.h"

namespace graspsim::viewer {

class TrialCache {
 public:
  // Scenes may include from the bundled assets and from `scene_dirs`.
  TrialCache(const ResultDirectory& results, const std::vector<std::string>& scene_dirs);

  // The trial's recording and, when `model` is given, its scene model. False when the trial has
  // no recording; throws InputError when a file is unreadable.
  bool get(const std::string& id, std::shared_ptr<const Recording>& recording, SceneModelPtr* model);

 private:
  struct Entry {
    std::string path;
    std::uintmax_t size = 0;
    std::filesystem::file_time_type mtime;
    std::shared_ptr<const Recording> recording;
    SceneModelPtr model;
    std::uint64_t used = 0;
  };
  static constexpr size_t kCachedTrials = 4;

  void store(const std::string& id, const Entry& entry);

  const ResultDirectory& results_;
  SceneLoadOptions scene_load_;
  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
  std::uint64_t clock_ = 0;
};

}  // namespace graspsim::viewer
