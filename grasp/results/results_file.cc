#include "grasp/results/results_file.h"

#include <filesystem>

#include "core/io/durable_files.h"
#include "grasp/results/result_json.h"

namespace graspsim {

ResultsFile readResultsFile(const std::string& path) {
  const JsonLines lines = readJsonLines(path);
  ResultsFile out;
  out.torn_last_line = lines.torn_last_line;
  out.results.reserve(lines.items.size());
  for (size_t i = 0; i < lines.items.size(); ++i)
    out.results.push_back(resultFromJson(lines.items[i], path + ":" + std::to_string(lines.line_numbers[i])));
  return out;
}

ResultsFile readCampaignResults(const std::string& dir) {
  return readResultsFile((std::filesystem::path(dir) / "results.jsonl").string());
}

}  // namespace graspsim
