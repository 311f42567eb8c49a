#include "core/mesh/imported_mesh.h"

namespace graspsim {

void ImportedMesh::scale(const Vec3& s) {
  surface.scale(s);
  if (mass_solid) mass_solid->scale(s);
}

void ImportedMesh::transform(const Pose& X) {
  surface.transform(X);
  if (mass_solid) mass_solid->transform(X);
}

}  // namespace graspsim
