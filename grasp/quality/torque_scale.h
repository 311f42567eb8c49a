// The torque scale ρ of the primitive wrenches (docs/quality.md): by default the largest distance
// from the object's centre of mass to its surface, which makes torques per ρ comparable to forces.
#pragma once

#include <vector>

#include "core/common/math.h"
#include "core/mesh/tri_mesh.h"

namespace graspsim {

// max_v |v − com| over the surface's vertices. For a polyhedron the farthest surface point is a
// vertex, so this is exact. Throws std::invalid_argument for no points or a result of 0.
double torqueScale(const std::vector<Vec3>& surface_points, const Vec3& com);
double torqueScale(const TriMesh& mesh, const Vec3& com);

}  // namespace graspsim
