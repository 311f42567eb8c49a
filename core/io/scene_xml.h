// The XML scene format (docs/scene-format.md): strict loading with includes. Every problem is
// reported as "file:line: message", all problems of a load in one InputError.
#pragma once

#include <string>
#include <vector>

#include "core/io/allowed_dirs.h"
#include "core/io/mesh_import.h"
#include "core/scene/model.h"
#include "core/scene/spec.h"

namespace graspsim {

// Bounds of one load, so that no scene file, however hostile, can crash graspsim or make it use
// unbounded time and memory (docs/scene-format.md, "Limits").
struct SceneLoadOptions {
  int max_include_depth = 32;
  int max_element_depth = 64;          // elements nested deeper, counted through includes, are refused
  int max_includes = 1000;             // <include> elements followed in one load, all files together
  size_t max_file_bytes = 64u << 20;   // one XML file larger than this is refused
  size_t max_total_bytes = 64u << 20;  // nor may all XML files of one load together exceed this
  // Where includes and meshes may resolve to (symlinks followed), besides the directory of the
  // top-level file (of a string: its base_dir), which is always allowed.
  std::vector<std::string> allowed_dirs = {bundledAssetDir()};
  MeshImportLimits mesh;
};

// Default options that also allow `asset_dir` (an asset directory other than the bundled one, e.g.
// $GRASPSIM_ASSETS) and each of `extra` (--allow-path): how programs load scenes named by a user.
SceneLoadOptions sceneLoadOptionsAllowing(const std::string& asset_dir, const std::vector<std::string>& extra);

// Parse only (names unresolved); the built-in materials are included.
SceneSpec loadSceneSpecFile(const std::string& path, const SceneLoadOptions& options = {});
// `name` is used in messages; relative paths (includes, meshes) resolve against base_dir.
SceneSpec loadSceneSpecString(const std::string& xml, const std::string& name, const std::string& base_dir,
                              const SceneLoadOptions& options = {});

// Parse and compile.
SceneModelPtr loadScene(const std::string& path, const SceneLoadOptions& options = {});
SceneModelPtr loadSceneString(const std::string& xml, const std::string& name = "<string>",
                              const std::string& base_dir = ".", const SceneLoadOptions& options = {});

}  // namespace graspsim
