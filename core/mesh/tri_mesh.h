// A triangle mesh as plain data, and the checks and integrals every consumer relies on.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/common/math.h"

namespace graspsim {

struct TriMesh {
  std::vector<Vec3> vertices;                 // (nvertex) positions [m] in the mesh frame
  std::vector<std::array<int, 3>> triangles;  // (ntriangle) vertex indices, counter-clockwise seen from outside

  size_t numVertices() const { return vertices.size(); }
  size_t numTriangles() const { return triangles.size(); }
  void scale(const Vec3& s);
  void transform(const Pose& X);
  void append(const TriMesh& other);
  Eigen::AlignedBox3d bounds() const;
};

// Problems that make a mesh unusable at all (NaN/Inf, bad indices, empty). Empty string: fine.
std::string findMeshDefect(const TriMesh& mesh);

// Topology of a mesh meant to bound a solid.
struct MeshTopology {
  size_t boundary_edges = 0;      // edges used by exactly one triangle (holes)
  size_t nonmanifold_edges = 0;   // edges used by more than two triangles
  size_t misoriented_edges = 0;   // edges traversed in the same direction by both triangles
  size_t degenerate_triangles = 0;
  bool closed() const { return boundary_edges == 0 && nonmanifold_edges == 0; }
  bool consistentlyOriented() const { return misoriented_edges == 0; }
};
MeshTopology analyzeTopology(const TriMesh& mesh);

// Mass properties of the solid bounded by a closed mesh with uniform density, by the divergence
// theorem over signed tetrahedra (exact for polyhedra).
struct SolidProperties {
  double volume = 0;                 // [m^3]; negative if the mesh is inside-out
  Vec3 centroid = Vec3::Zero();      // [m] in the mesh frame
  Mat3 inertia_unit = Mat3::Zero();  // inertia about the centroid per unit density [m^5]
};
SolidProperties solidProperties(const TriMesh& mesh);

}  // namespace graspsim
