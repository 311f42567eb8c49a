// Cheap checks of what a mesh file declares about its own size, before assimp reads it: a header
// that promises more data than the file holds (which makes assimp's OFF reader fail an internal
// assertion and abort), negative counts, or more triangles or vertices than allowed are refused
// here, at the cost of one pass over the text and without building anything. Formats and
// variants without declared sizes pass; the import itself checks its result against the same caps.
#pragma once

#include <cstdint>
#include <string>

namespace graspsim::mesh_importer {

struct SizeCaps {
  uint64_t max_triangles = 0;
  uint64_t max_vertices = 0;
};

// `ext` is the lower-case extension with its dot. Returns the problem, or "" when the file may go
// on to the importer.
std::string checkDeclaredSizes(const std::string& path, const std::string& ext, const SizeCaps& caps);

}  // namespace graspsim::mesh_importer
