// Configuration files (campaigns, parameter searches) in JSON or YAML, read into one JSON value so
// every consumer validates a single representation. YAML is chosen by the extension .yaml/.yml.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace graspsim {

// Throws InputError naming the file (and, for YAML, the line) when it cannot be read or parsed;
// `what` names the kind of file in "cannot open <what>".
nlohmann::json readConfigFile(const std::string& path, const std::string& what = "file");

// YAML text to JSON: mappings become objects (keys must be scalars), sequences arrays, plain
// scalars numbers / booleans / null where YAML 1.2's core schema says so, strings otherwise;
// quoted scalars stay strings. `source` names the text in errors.
nlohmann::json yamlToJson(const std::string& text, const std::string& source);

}  // namespace graspsim
