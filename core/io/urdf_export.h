// URDF export (docs/export-import.md): a scene holding one robot (one tree of bodies hanging on the world
// through a single root body) as a URDF that the URDF import (urdf_import.h) reads back to the
// same bodies, joints, limits, masses, inertias, kinematics and frames. What URDF has no word
// for is said in graspsim's <graspsim .../> extension elements (ignored by other URDF readers):
// body kinds and materials, joint accelerations. Capsules become a cylinder and two spheres;
// meshes are written as binary STL beside the file; sensors are not exported.
#pragma once

#include <string>
#include <vector>

#include "core/io/export_files.h"
#include "core/scene/model.h"

namespace graspsim {

struct UrdfExport {
  std::string xml;
  std::vector<ExportFile> meshes;  // named relative to the URDF file
};

// Throws InputError when the scene is not one tree (no body, or several on the world).
UrdfExport exportUrdf(const SceneModel& model);

}  // namespace graspsim
