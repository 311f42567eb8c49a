// A mesh as graspsim imports it from a file (core/io/mesh_import.h): the repaired surface, which
// collides and is drawn, the closed solid its mass properties come from when that surface is not
// closed, and what the repair found and did.
#pragma once

#include <optional>

#include "core/mesh/mesh_repair_report.h"
#include "core/mesh/tri_mesh.h"

namespace graspsim {

struct ImportedMesh {
  TriMesh surface;
  std::optional<TriMesh> mass_solid;  // closed parts plus the convex hull of the open ones; none: `surface` is closed
  MeshRepairReport repair;

  // Both meshes alike (scale as TriMesh::scale, mirroring keeps the winding outward).
  void scale(const Vec3& s);
  void transform(const Pose& X);
};

}  // namespace graspsim
