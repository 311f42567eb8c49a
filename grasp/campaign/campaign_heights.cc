#include "grasp/campaign/campaign_heights.h"

#include <cmath>
#include <set>

#include "grasp/trial/database_heights.h"

namespace graspsim {

nlohmann::json campaignDatabaseHeights(const std::vector<PlannedTrial>& trials, const std::string& asset_dir) {
  std::set<std::string> sets;
  for (const PlannedTrial& t : trials) {
    const PlannerConfig& planner = t.config.planner;
    if (std::isnan(planner.zmin) || std::isnan(planner.zmax))
      sets.insert(heightSetFor(asset_dir, t.config.object.name, !t.config.object.mesh.empty()));
  }
  nlohmann::json out = nlohmann::json::object();
  for (const std::string& set : sets) out[set] = databaseHeightsToJson(databaseHeights(asset_dir, set));
  return out;
}

void rememberManifestHeights(const nlohmann::json& manifest, const std::string& asset_dir, const FieldPath& where) {
  const auto it = manifest.find("database_heights");
  if (it == manifest.end()) return;
  if (!it->is_object()) (where / "database_heights").fail("expected an object");
  for (const auto& [set, heights] : it->items())
    rememberDatabaseHeights(asset_dir, set, databaseHeightsFromJson(heights, where / "database_heights" / set));
}

}  // namespace graspsim
