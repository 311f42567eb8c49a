#include "core/io/allowed_dirs.h"

#include <algorithm>
#include <filesystem>

namespace graspsim {

namespace fs = std::filesystem;

std::string bundledAssetDir() { return GRASPSIM_ASSET_DIR; }

void AllowedDirs::add(const std::string& dir) {
  std::error_code ec;
  const fs::path canonical = fs::canonical(dir.empty() ? "." : dir, ec);
  if (ec || !fs::is_directory(canonical, ec)) return;
  if (std::find(dirs_.begin(), dirs_.end(), canonical.string()) == dirs_.end()) dirs_.push_back(canonical.string());
}

AllowedDirs::Resolved AllowedDirs::resolve(const std::string& path) const {
  std::error_code ec;
  const fs::path canonical = fs::canonical(path, ec);
  if (ec) return {};
  Resolved r{Verdict::Outside, canonical.string()};
  for (const fs::path dir : dirs_) {
    // Component-wise, so that /data/scenes-old is not inside /data/scenes.
    if (std::mismatch(dir.begin(), dir.end(), canonical.begin(), canonical.end()).first == dir.end())
      r.verdict = Verdict::Inside;
  }
  return r;
}

std::string AllowedDirs::list() const {
  std::string s;
  for (const auto& d : dirs_) s += (s.empty() ? "" : ", ") + d;
  return s.empty() ? "none" : s;
}

}  // namespace graspsim
