// Repair of a mesh as files give it (duplicate vertices, degenerate triangles, split borders,
// inconsistent winding, non-manifold edges and vertices, small holes) with CGAL's Polygon Mesh
// Processing, and the closed solid its mass properties come from. CGAL (header-only and slow to
// compile) is included here and in canonical_hull.cc only; both run in the import helper process.
#pragma once

#include "core/io/mesh_wire.h"

namespace graspsim::mesh_importer {

// Throws std::runtime_error when a vertex is not finite or no triangle is left after the repair.
mesh_wire::Imported repairMesh(const mesh_wire::FlatMesh& raw);

}  // namespace graspsim::mesh_importer
