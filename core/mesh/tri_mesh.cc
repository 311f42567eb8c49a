#include "core/mesh/tri_mesh.h"

#include <cmath>
#include <map>
#include <sstream>

namespace graspsim {

void TriMesh::scale(const Vec3& s) {
  for (auto& v : vertices) v = v.cwiseProduct(s);
  // A mirroring scale flips the winding; keep triangles counter-clockwise from outside.
  if (s.x() * s.y() * s.z() < 0)
    for (auto& t : triangles) std::swap(t[1], t[2]);
}

void TriMesh::transform(const Pose& X) {
  for (auto& v : vertices) v = X * v;
}

void TriMesh::append(const TriMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

Eigen::AlignedBox3d TriMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

std::string findMeshDefect(const TriMesh& mesh) {
  if (mesh.vertices.empty() || mesh.triangles.empty()) return "mesh is empty (no vertices or no triangles)";
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) {
      std::ostringstream out;
      out << "vertex " << i << " is not finite (NaN or Inf)";
      return out.str();
    }
  }
  const int n = static_cast<int>(mesh.vertices.size());
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int k : mesh.triangles[i]) {
      if (k < 0 || k >= n) {
        std::ostringstream out;
        out << "triangle " << i << " uses vertex index " << k << " outside [0, " << n - 1 << "]";
        return out.str();
      }
    }
  }
  return {};
}

MeshTopology analyzeTopology(const TriMesh& mesh) {
  MeshTopology topo;
  // For each undirected edge: how often it appears in each direction.
  std::map<std::pair<int, int>, std::pair<int, int>> edges;
  for (const auto& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++topo.degenerate_triangles;
      continue;
    }
    const Vec3 cross = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    if (cross.norm() == 0.0) ++topo.degenerate_triangles;
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      auto& count = edges[{std::min(a, b), std::max(a, b)}];
      (a < b ? count.first : count.second)++;
    }
  }
  for (const auto& [edge, count] : edges) {
    const int uses = count.first + count.second;
    if (uses == 1) ++topo.boundary_edges;
    else if (uses > 2) ++topo.nonmanifold_edges;
    else if (count.first != 1) ++topo.misoriented_edges;
  }
  return topo;
}

SolidProperties solidProperties(const TriMesh& mesh) {
  // Integrals over the solid of 1, x, and x x^T via signed tetrahedra (origin, a, b, c).
  // For a tetrahedron with vertices 0, a, b, c and volume V (= det/6):
  //   int x dV = V (a+b+c)/4,   int x x^T dV = V/20 (S + s s^T), S = a a^T + b b^T + c c^T, s = a+b+c.
  double volume = 0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  // Shift to a point near the mesh to keep the sums well conditioned for far-away meshes.
  const Vec3 ref = mesh.vertices.empty() ? Vec3::Zero() : mesh.vertices[0];
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - ref, b = mesh.vertices[t[1]] - ref, c = mesh.vertices[t[2]] - ref;
    const double V = a.dot(b.cross(c)) / 6.0;
    const Vec3 s = a + b + c;
    volume += V;
    first += V * s / 4.0;
    second += V / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  SolidProperties props;
  props.volume = volume;
  if (volume == 0.0) return props;
  const Vec3 centroid_rel = first / volume;
  props.centroid = centroid_rel + ref;
  // Second moment about the centroid, then inertia = tr(C) I - C.
  const Mat3 C = second - volume * centroid_rel * centroid_rel.transpose();
  props.inertia_unit = C.trace() * Mat3::Identity() - C;
  return props;
}

}  // namespace graspsim
