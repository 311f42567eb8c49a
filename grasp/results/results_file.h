// A campaign's results.jsonl read as typed results: the one reader, with the one policy of
// core/io/durable_files.h for a bad line (a torn last line is skipped and reported; a bad line
// elsewhere is an InputError naming path:line).
#pragma once

#include <string>
#include <vector>

#include "grasp/results/trial_result.h"

namespace graspsim {

struct ResultsFile {
  std::vector<TrialResult> results;  // in file order (finishing order)
  std::string torn_last_line;        // "" or the note of a skipped torn last line
};

ResultsFile readResultsFile(const std::string& path);
// <dir>/results.jsonl
ResultsFile readCampaignResults(const std::string& dir);

}  // namespace graspsim
