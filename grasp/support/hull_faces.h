// The faces of a 3D convex hull: Qhull's triangles merged into planar convex polygons, which is
// what an object can rest on. Nearly coplanar triangles (within an angle and a distance) are one
// face, because mesh files round their coordinates and a face split by round-off is still one face.
#pragma once

#include <array>
#include <vector>

#include "core/common/math.h"

namespace graspsim {

struct HullFace {
  Vec3 normal = Vec3::UnitZ();  // unit, outward
  double offset = 0;            // the face plane is normal·x = offset; the hull has normal·x <= offset
  std::vector<Vec3> polygon;    // convex corners on the plane, counter-clockwise seen from outside
  std::vector<int> vertices;    // indices of the input points on this face (corners and others)
  std::vector<std::array<int, 3>> triangles;  // the hull triangles merged into it (input indices)
  double area = 0;              // [m^2] of `polygon`
};

struct HullFaceTolerances {
  double angle = 1e-3;     // [rad] triangles whose normals differ less may share a face...
  double distance = 1e-5;  // [m] ...if their corners lie this close to the face's plane
};

// Faces of conv(points), largest first. Throws std::invalid_argument when the points do not span
// 3D (flat, collinear, too few) or Qhull fails on them.
std::vector<HullFace> hullFaces(const std::vector<Vec3>& points, const HullFaceTolerances& tol = {});

}  // namespace graspsim
