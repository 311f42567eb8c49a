// The blind planner's height limits computed from the object database (docs/approach-objective.md,
// "Heights"): zmin and zmax are the lowest and the highest top of any object of a set over its
// support modes (the trial's three most probable resting poses, from the hull alone: no engine),
// so adding or changing an object changes them, and nothing is a hand-set constant.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/io/strict_json.h"
#include "grasp/planning/approach_planner.h"

namespace graspsim {

// Support modes per object that count: the campaigns' supports 0, 1, 2.
constexpr int kDatabaseSupportModes = 3;

struct DatabaseHeights {
  double zmin = 0, zmax = 0;     // [m]
  std::string lowest, highest;   // "banana (support 0)": where each limit comes from
};

// Over the objects of `set` in `asset_dir`'s database. Computed once per (asset_dir, set) in a
// process (a few hundred milliseconds), then cached. InputError for an empty set.
DatabaseHeights databaseHeights(const std::string& asset_dir, const std::string& set);

// Heights computed by another process of the same run: a campaign computes them once and writes
// them into manifest.json, and each trial worker puts them into its own cache with this, instead
// of importing every object of the set again for each trial. Later calls for (asset_dir, set) in
// this process then return `heights`.
void rememberDatabaseHeights(const std::string& asset_dir, const std::string& set, const DatabaseHeights& heights);
// {"zmin": ..., "zmax": ..., "lowest": "...", "highest": "..."}: doubles exactly, so the worker
// plans with the very bits the parent computed.
nlohmann::json databaseHeightsToJson(const DatabaseHeights& heights);
DatabaseHeights databaseHeightsFromJson(const nlohmann::json& j, const FieldPath& where);

// The set whose heights a trial's blind planner uses: the object's own set for a database object,
// the paper set for a user's mesh or a foreign object (the reproduction database).
std::string heightSetFor(const std::string& asset_dir, const std::string& object_name, bool is_mesh);

// config's NaN zmin/zmax from databaseHeights(asset_dir, set) (resolveBlindHeights).
void resolveDatabaseHeights(PlannerConfig& config, const std::string& asset_dir, const std::string& set);

}  // namespace graspsim
