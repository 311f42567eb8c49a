// The one place graspsim calls assimp: every mesh of a file, node transforms applied, as one flat
// mesh. Runs inside the helper process only (main.cc), never in graspsim itself.
#pragma once

#include <cstdint>
#include <string>

#include "core/io/mesh_wire.h"

namespace graspsim::mesh_importer {

// Throws std::runtime_error with assimp's message when the file cannot be read, or when it holds
// more triangles or vertices than allowed; std::bad_alloc when memory ran out during the import.
mesh_wire::FlatMesh readWithAssimp(const std::string& path, uint64_t max_triangles, uint64_t max_vertices);

}  // namespace graspsim::mesh_importer
