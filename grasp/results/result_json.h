// The one writer and the one reader of a trial result as JSON (result.json, a results.jsonl line);
// the format is docs/results-format.md.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "grasp/results/trial_result.h"

namespace graspsim {

// The version written in "format_version"; a reader refuses newer ones.
constexpr int kResultFormatVersion = 1;

nlohmann::json resultToJson(const TrialResult& result);
// The same without the wall-clock fields (wall_seconds, phase_seconds): what two runs of the same
// trial agree on, bit for bit.
nlohmann::json resultToJsonWithoutWallClock(const TrialResult& result);

// Throws InputError naming `where` (e.g. "results.jsonl:12" or a result.json path) and the field
// for a value of the wrong type, an unknown outcome or a newer format version. Fields written by
// earlier versions may be missing; they take their defaults.
TrialResult resultFromJson(const nlohmann::json& j, const std::string& where);

}  // namespace graspsim
