#include "grasp/quality/torque_scale.h"

#include <algorithm>
#include <stdexcept>

namespace graspsim {

double torqueScale(const std::vector<Vec3>& surface_points, const Vec3& com) {
  double rho = 0;
  for (const Vec3& v : surface_points) rho = std::max(rho, (v - com).norm());
  if (!(rho > 0)) throw std::invalid_argument("torqueScale: no surface points away from the centre of mass");
  return rho;
}

double torqueScale(const TriMesh& mesh, const Vec3& com) { return torqueScale(mesh.vertices, com); }

}  // namespace graspsim
