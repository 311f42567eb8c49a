// The support-modes file of an object, `<name>.support.json` next to its scene file in
// assets/objects/ (a foreign object's next to its mesh in assets/objects/foreign/): the one typed definition of the format, read and written here only
// (docs/support-poses.md, "The stored modes"). `graspsim support --write` (re)computes the files;
// tests/grasp/support checks that the committed ones are current.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "grasp/support/object_support_modes.h"

namespace graspsim {

// assets/objects/<object>.support.json
std::string supportModesPath(const std::string& asset_dir, const std::string& object);
// assets/objects/foreign/<object>.support.json
std::string foreignSupportModesPath(const std::string& asset_dir, const std::string& object);

nlohmann::json supportModesToJson(const ObjectSupportModes& modes);
// Strict: unknown keys, wrong types and bad values are InputErrors naming `source` and the field.
ObjectSupportModes supportModesFromJson(const nlohmann::json& j, const std::string& source);

// Nothing when the file does not exist; InputError when it cannot be read or parsed.
std::optional<ObjectSupportModes> readSupportModesFile(const std::string& path);
// Written atomically; numbers round-trip exactly.
void writeSupportModesFile(const std::string& path, const ObjectSupportModes& modes);

}  // namespace graspsim
