// The planner's output as JSON (documented in docs/approach-objective.md, "Output").
#pragma once

#include <nlohmann/json.hpp>

#include "grasp/planning/approach_planner.h"

namespace graspsim {

nlohmann::json approachToJson(const Approach& a);
nlohmann::json planToJson(const PlanResult& plan, const PlannerConfig& config);
nlohmann::json contourToJson(const Contour2D& c);
nlohmann::json plannerConfigToJson(const PlannerConfig& c);
// Reads the fields present in `j` over `config` (unknown keys are an InputError naming them).
void plannerConfigFromJson(const nlohmann::json& j, PlannerConfig& config, const std::string& where);

}  // namespace graspsim
