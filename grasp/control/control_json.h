// TactileControlParams as JSON: campaign files, parameter search files and trial results share
// this one definition (keys = the struct's field names).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/strict_json.h"
#include "grasp/control/tactile_grasp_controller.h"

namespace graspsim {

nlohmann::json controlParamsToJson(const TactileControlParams& p);
// Reads the fields present in `j` (the object at `where`) over `p`; unknown keys or anything but a
// finite number are an InputError naming the file and field. Ranges are TactileControlParams::validate's.
void controlParamsFromJson(const nlohmann::json& j, TactileControlParams& p, const FieldPath& where);
// The field names, in declaration order.
const std::vector<std::string>& controlParamNames();
// The field called `name` (InputError naming `where` if there is none).
double& controlParam(TactileControlParams& p, const std::string& name, const std::string& where);

}  // namespace graspsim
