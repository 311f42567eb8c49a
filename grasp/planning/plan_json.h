// The planner's output as JSON (documented in docs/approach-objective.md, "Output").
#pragma once

#include <nlohmann/json.hpp>

#include "core/io/strict_json.h"

#include "grasp/planning/approach_planner.h"

namespace graspsim {

nlohmann::json approachToJson(const Approach& a);
nlohmann::json planToJson(const PlanResult& plan, const PlannerConfig& config);
nlohmann::json contourToJson(const Contour2D& c);
nlohmann::json plannerConfigToJson(const PlannerConfig& c);
// Reads the fields present in `j` (the object at `where`) over `config`, then validates it; unknown
// keys and wrong types or values are an InputError naming the file and field.
void plannerConfigFromJson(const nlohmann::json& j, PlannerConfig& config, const FieldPath& where);
// The same from a JSON or YAML file (`plan --config`, `trial --config`; core/io/config_file.h): a
// file that cannot be opened or parsed is an InputError naming it (and the line).
void readPlannerConfigFile(const std::string& path, PlannerConfig& config);

}  // namespace graspsim
