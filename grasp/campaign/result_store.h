// A campaign directory on disk: manifest.json, results.jsonl (one typed result per finished
// trial, appended and fsync'ed), trials/<id>/ and the reports/ and recordings/ views of them.
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp/results/trial_result.h"

namespace graspsim {

class DirectoryLock;
struct CampaignConfig;
struct PlannedTrial;

nlohmann::json campaignManifest(const CampaignConfig& config, const std::vector<PlannedTrial>& trials);

// The outcomes that say nothing about the grasp, only that the trial did not get to its end
// (`crashed`, `timeout`, `invalid`): --resume runs those trials again.
bool runsAgainOnResume(Outcome outcome);

class ResultStore {
 public:
  explicit ResultStore(std::string dir);
  ~ResultStore();
  // Creates the directory, locks it for as long as the store lives (a directory in use by another
  // run is an InputError naming it) and writes the manifest; with resume, checks it is the same
  // campaign, and drops the result lines of trials that run again (runsAgainOnResume), rewriting
  // results.jsonl atomically. Write failures are StorageErrors.
  void begin(const nlohmann::json& manifest, bool resume);
  // The results already in results.jsonl (read by the one reader: a torn last line is skipped and
  // reported on stderr, a bad line elsewhere is an InputError naming it).
  const std::vector<TrialResult>& existing() const { return existing_; }
  std::set<std::string> finishedIds() const;
  int successes() const;
  // Links the trial's report and recording into reports/ and recordings/, then appends its result
  // line (fsync'ed before returning). Throws StorageError when either fails.
  void append(const TrialResult& result, const std::string& trial_dir);

 private:
  std::string dir_;
  std::vector<TrialResult> existing_;
  std::unique_ptr<DirectoryLock> lock_;
};

}  // namespace graspsim
