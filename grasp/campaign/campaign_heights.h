// The blind planner's database heights in a campaign (grasp/trial/database_heights.h): computed
// once by the campaign and written into manifest.json as "database_heights", which each trial
// worker reads back into its own cache. Without this, every trial's worker imported the mesh of
// every object of its set (12 mesh imports for a paper-set trial) to find the same two numbers.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/strict_json.h"
#include "grasp/campaign/campaign.h"

namespace graspsim {

// {"paper": {"zmin": ..., ...}, ...}: one entry per height set that a trial of `trials` computes
// (zmin or zmax not given); empty when every trial gives both.
nlohmann::json campaignDatabaseHeights(const std::vector<PlannedTrial>& trials, const std::string& asset_dir);

// Remembers the manifest's "database_heights" in this process (rememberDatabaseHeights). A manifest
// written before they were recorded has none: the worker then computes them as it always did.
void rememberManifestHeights(const nlohmann::json& manifest, const std::string& asset_dir, const FieldPath& where);

}  // namespace graspsim
