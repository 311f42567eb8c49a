// What `graspsim serve` shows: a campaign directory (manifest.json, results.jsonl, trials/<id>/) or
// a single trial directory (result.json at its root). Trials are looked up by id in a table built
// from the directory listing, never by joining request text into a path.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp/results/trial_result.h"

namespace graspsim::viewer {

class ResultDirectory {
 public:
  enum class Layout { Detect, Campaign, Trial };
  // Throws InputError when `dir` is not a directory, or (Detect) neither a campaign nor a trial
  // directory. Campaign/Trial: a directory being written (by run/trial --serve), whatever it holds
  // yet; `trial_id` names a single trial before its result.json exists.
  explicit ResultDirectory(std::string dir, Layout layout = Layout::Detect, std::string trial_id = "");

  bool isCampaign() const { return campaign_; }
  const std::string& root() const { return root_; }
  // The name shown in the viewer (the directory's own name).
  std::string name() const;

  // {"kind", "name", "manifest", "summary"} (docs/http-api.md), re-read on every call.
  nlohmann::json campaign() const;
  // Finished trials (result lines, or the single result.json); re-read on every call. A bad
  // results.jsonl line is an InputError naming it (a torn last line is skipped: still being written).
  std::vector<TrialResult> finishedTrials() const;
  // The folder of trial `id`, if it exists (ids are [A-Za-z0-9_.-]+, not starting with a dot).
  std::optional<std::string> trialDir(const std::string& id) const;
  // A file of a trial by its role: "result", "plan", "recording", "scene", "report", "camera".
  std::optional<std::string> trialFile(const std::string& id, const std::string& role) const;

  static bool validId(const std::string& id);

 private:
  std::string root_;
  bool campaign_ = false;
  std::string trial_id_;
};

// A JSON file, or null when it is missing or unreadable (the viewer shows what is there).
nlohmann::json readJsonOrNull(const std::string& path);
// A result.json read by the one result reader, or nothing when missing or unreadable.
std::optional<TrialResult> readResultOrNothing(const std::string& path);

}  // namespace graspsim::viewer
