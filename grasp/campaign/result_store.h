// A campaign directory on disk: manifest.json, results.jsonl (one typed result per finished
// trial, appended and fsync'ed), trials/<id>/ and the reports/ and recordings/ views of them.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp/results/trial_result.h"

namespace graspsim {

struct CampaignConfig;
struct PlannedTrial;

nlohmann::json campaignManifest(const CampaignConfig& config, const std::vector<PlannedTrial>& trials);

class ResultStore {
 public:
  explicit ResultStore(std::string dir);
  // Creates the directory and writes the manifest; with resume, checks it is the same campaign.
  void begin(const nlohmann::json& manifest, bool resume);
  // The results already in results.jsonl (read by the one reader: a torn last line is skipped and
  // reported on stderr, a bad line elsewhere is an InputError naming it).
  const std::vector<TrialResult>& existing() const { return existing_; }
  std::set<std::string> finishedIds() const;
  int successes() const;
  // Appends one result line (flushed to disk before returning) and links the trial's report and
  // recording into reports/ and recordings/.
  void append(const TrialResult& result, const std::string& trial_dir);

 private:
  std::string dir_;
  std::vector<TrialResult> existing_;
};

}  // namespace graspsim
