#include "grasp/trial/database_heights.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "grasp/trial/object_scene.h"
#include "grasp/trial/support_modes.h"

namespace graspsim {

namespace {

DatabaseHeights computeDatabaseHeights(const std::string& asset_dir, const std::string& set) {
  const std::vector<std::string> names = databaseObjects(asset_dir, set);
  if (names.empty()) throw InputError(SourceLoc{asset_dir + "/objects/objects.json", 0}, "no object in the set '" + set + "'");
  DatabaseHeights h;
  h.zmin = std::numeric_limits<double>::infinity();
  h.zmax = -std::numeric_limits<double>::infinity();
  for (const std::string& name : names) {
    ObjectSource source;
    source.name = name;
    const ObjectScene scene = buildObjectScene(asset_dir, source);
    std::vector<SupportMode> modes = supportModes(scene);
    if (modes.size() > static_cast<size_t>(kDatabaseSupportModes)) modes.resize(kDatabaseSupportModes);
    for (const SupportMode& mode : modes) {
      const std::string where = name + " (support " + std::to_string(mode.rank) + ")";
      // To the micrometre the database's mesh files are written in: the loader's single-precision
      // vertices add ~1e-9 m of noise that is no height.
      const double height = std::round(mode.height * 1e6) / 1e6;
      if (height < h.zmin) h.zmin = height, h.lowest = where;
      if (height > h.zmax) h.zmax = height, h.highest = where;
    }
  }
  return h;
}

// The process's heights per (asset_dir, set), computed here or remembered from another process.
struct HeightsCache {
  std::mutex mutex;
  std::map<std::pair<std::string, std::string>, DatabaseHeights> heights;
};

HeightsCache& heightsCache() {
  static HeightsCache cache;
  return cache;
}

}  // namespace

DatabaseHeights databaseHeights(const std::string& asset_dir, const std::string& set) {
  HeightsCache& cache = heightsCache();
  const std::lock_guard<std::mutex> lock(cache.mutex);
  const auto key = std::make_pair(asset_dir, set);
  auto it = cache.heights.find(key);
  if (it == cache.heights.end()) it = cache.heights.emplace(key, computeDatabaseHeights(asset_dir, set)).first;
  return it->second;
}

void rememberDatabaseHeights(const std::string& asset_dir, const std::string& set, const DatabaseHeights& heights) {
  HeightsCache& cache = heightsCache();
  const std::lock_guard<std::mutex> lock(cache.mutex);
  cache.heights[std::make_pair(asset_dir, set)] = heights;
}

nlohmann::json databaseHeightsToJson(const DatabaseHeights& h) {
  return {{"zmin", h.zmin}, {"zmax", h.zmax}, {"lowest", h.lowest}, {"highest", h.highest}};
}

DatabaseHeights databaseHeightsFromJson(const nlohmann::json& j, const FieldPath& where) {
  FieldReader r(j, where);
  DatabaseHeights h;
  h.zmin = r.number("zmin", NumberRange::above(0));
  h.zmax = r.number("zmax", NumberRange::above(0));
  h.lowest = r.string("lowest");
  h.highest = r.string("highest");
  r.finish();
  if (h.zmin > h.zmax) where.fail("zmin is above zmax");
  return h;
}

std::string heightSetFor(const std::string& asset_dir, const std::string& object_name, bool is_mesh) {
  if (is_mesh) return "paper";
  const std::vector<std::string> database = databaseObjects(asset_dir);
  const bool in_database = std::find(database.begin(), database.end(), object_name) != database.end();
  // A foreign object is an unknown object like a user's mesh (its name is checked when its scene is built).
  return in_database ? databaseObjectSet(asset_dir, object_name) : "paper";
}

void resolveDatabaseHeights(PlannerConfig& config, const std::string& asset_dir, const std::string& set) {
  if (!std::isnan(config.zmin) && !std::isnan(config.zmax)) return;  // both given: nothing to compute
  const DatabaseHeights h = databaseHeights(asset_dir, set);
  resolveBlindHeights(config, h.zmin, h.zmax);
}

}  // namespace graspsim
