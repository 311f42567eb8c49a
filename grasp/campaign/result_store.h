// A campaign directory on disk: manifest.json, results.jsonl (one line per finished trial, appended
// and flushed, fsync'ed), trials/<id>/ and the reports/ and recordings/ views of them.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace graspsim {

struct CampaignConfig;
struct PlannedTrial;

nlohmann::json campaignManifest(const CampaignConfig& config, const std::vector<PlannedTrial>& trials);

class ResultStore {
 public:
  explicit ResultStore(std::string dir);
  // Creates the directory and writes the manifest; with resume, checks it is the same campaign.
  void begin(const nlohmann::json& manifest, bool resume);
  std::set<std::string> finishedIds() const;
  int successes() const;
  // Appends one result line (flushed to disk before returning) and links the trial's report and
  // recording into reports/ and recordings/.
  void append(const nlohmann::json& result, const std::string& trial_dir);

 private:
  std::string dir_;
};

// Every complete line of results.jsonl (a torn last line from a crash is ignored).
std::vector<nlohmann::json> readResults(const std::string& dir);
// The same for any JSON-lines file; a missing file has no lines.
std::vector<nlohmann::json> readJsonLines(const std::string& path);
// Appends one line and fsyncs it before returning (a torn last line is cut first).
void appendJsonLine(const std::string& path, const nlohmann::json& item);
// Write `text` to `path` atomically (temp file + rename).
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace graspsim
