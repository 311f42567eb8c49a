// The directories one scene load may read from. Includes and meshes must resolve inside one of
// them after every symlink is followed (canonical paths), so a scene file cannot make graspsim
// read, or reveal the existence of, files elsewhere on the machine through "../", an absolute
// path or a link.
#pragma once

#include <string>
#include <vector>

namespace graspsim {

// The bundled assets directory (assets/ of the source tree this was built from).
std::string bundledAssetDir();

class AllowedDirs {
 public:
  // A directory that does not exist is skipped: nothing resolves inside it.
  void add(const std::string& dir);

  enum class Verdict { Inside, Outside, Missing };
  struct Resolved {
    Verdict verdict = Verdict::Missing;
    std::string canonical;  // the path with symlinks resolved (Inside and Outside)
  };
  Resolved resolve(const std::string& path) const;

  std::string list() const;  // "dir, dir" for messages

 private:
  std::vector<std::string> dirs_;  // canonical
};

}  // namespace graspsim
