#include "grasp/campaign/campaign_modes.h"

#include <filesystem>
#include <fstream>

#include "grasp/campaign/campaign.h"
#include "grasp/trial/support_modes.h"

namespace graspsim {

using json = nlohmann::json;

int distinctModeCount(const std::string& object, const std::string& asset_dir) {
  ObjectSource source;
  source.name = object;
  return static_cast<int>(supportModes(buildObjectScene(asset_dir, source)).size());
}

std::vector<SkippedSupport> skippedSupports(const CampaignConfig& c, const std::string& asset_dir) {
  std::vector<SkippedSupport> out;
  for (const std::string& object : c.objects.empty() ? databaseObjects(asset_dir) : c.objects) {
    const int modes = distinctModeCount(object, asset_dir);
    for (int support : c.supports)
      if (support >= modes) out.push_back({object, support, modes});
  }
  return out;
}

json skippedSupportsToJson(const std::vector<SkippedSupport>& skipped) {
  json out = json::array();
  for (const SkippedSupport& s : skipped)
    out.push_back({{"object", s.object}, {"support", s.support}, {"distinct_modes", s.modes}, {"reason", "not a distinct mode"}});
  return out;
}

std::vector<SkippedSupport> readSkippedSupports(const std::string& campaign_dir) {
  std::ifstream in(std::filesystem::path(campaign_dir) / "manifest.json");
  if (!in) return {};
  const json manifest = json::parse(in, nullptr, false);
  std::vector<SkippedSupport> out;
  if (manifest.is_discarded() || !manifest.contains("skipped") || !manifest["skipped"].is_array()) return out;
  for (const json& s : manifest["skipped"])
    out.push_back({s.value("object", ""), s.value("support", 0), s.value("distinct_modes", 0)});
  return out;
}

std::vector<std::string> describeSkipped(const std::vector<SkippedSupport>& skipped) {
  std::vector<std::string> lines;
  for (size_t i = 0; i < skipped.size();) {
    std::string line = skipped[i].object + ": support ";
    const size_t first = i;
    for (; i < skipped.size() && skipped[i].object == skipped[first].object; ++i)
      line += (i == first ? "" : ", ") + std::to_string(skipped[i].support);
    const int n = skipped[first].modes;
    lines.push_back(line + " (" + std::to_string(n) + " distinct mode" + (n == 1 ? "" : "s") + ")");
  }
  return lines;
}

}  // namespace graspsim
