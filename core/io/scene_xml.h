// The XML scene format (docs/scene-format.md): strict loading with includes. Every problem is
// reported as "file:line: message", all problems of a load in one InputError.
#pragma once

#include <string>

#include "core/scene/model.h"
#include "core/scene/spec.h"

namespace graspsim {

struct SceneLoadOptions {
  int max_include_depth = 32;
  size_t max_file_bytes = 64u << 20;  // XML files larger than this are refused
};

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
