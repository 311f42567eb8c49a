// Mesh files through assimp, guarded: the extension is checked against an allowlist before assimp
// sees the file, and the result is checked (finite vertices, valid indices, not empty).
#pragma once

#include <memory>
#include <string>

#include "core/common/error.h"
#include "core/mesh/tri_mesh.h"

namespace graspsim {

// Formats we accept: ".stl", ".obj", ".ply", ".off", ".dae" (case-insensitive).
bool isAllowedMeshExtension(const std::string& path);
std::string allowedMeshExtensions();  // for messages

struct MeshImportLimits {
  size_t max_file_bytes = 256u << 20;
  size_t max_triangles = 4'000'000;
};

// Loads all meshes of the file, node transforms applied, merged into one TriMesh; vertices at
// identical positions are welded so that closed meshes from per-face formats (STL) stay closed.
// Throws InputError naming `where` (the referencing XML line) and the file on any problem.
TriMesh importMesh(const std::string& path, const SourceLoc& where, const MeshImportLimits& limits = {});

}  // namespace graspsim
