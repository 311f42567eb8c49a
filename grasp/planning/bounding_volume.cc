#include "grasp/planning/bounding_volume.h"

namespace graspsim {

const char* boundingVolumeKindName(BoundingVolumeKind kind) {
  return kind == BoundingVolumeKind::Prism ? "prism" : "view_cone";
}

Contour2D BoundingVolume::crossSection(double z) const { return sectionOf(contour, z); }

Contour2D BoundingVolume::sectionOf(const Contour2D& base, double z) const {
  if (kind == BoundingVolumeKind::Prism || camera_W.z() <= 0) return base;
  // Points on a ray from the camera through the table point p0 sit at p0 + (c - p0) z / h.
  return scaledTowards(base, camera_W.head<2>(), z / camera_W.z());
}

Contour2D BoundingVolume::topOf(const Contour2D& base) const { return sectionOf(base, zmax); }

namespace {
// A closed prism-like solid between a bottom and a top polygon with matching vertices.
TriMesh loft(const std::vector<Vec2>& bottom, const std::vector<Vec2>& top, double z0, double z1) {
  TriMesh m;
  const int n = static_cast<int>(bottom.size());
  for (const auto& p : bottom) m.vertices.emplace_back(p.x(), p.y(), z0);
  for (const auto& p : top) m.vertices.emplace_back(p.x(), p.y(), z1);
  // Caps as fans (the polygons passed here are convex).
  for (int i = 1; i + 1 < n; ++i) {
    m.triangles.push_back({0, i + 1, i});          // bottom faces down
    m.triangles.push_back({n, n + i, n + i + 1});  // top faces up
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.triangles.push_back({i, j, n + j});
    m.triangles.push_back({i, n + j, n + i});
  }
  return m;
}
}  // namespace

std::vector<TriMesh> BoundingVolume::convexPieces() const {
  Contour2D base = simplify(contour, 5e-4);
  base.makeCounterClockwise();
  // The top keeps the base's vertex order so the pieces' vertices match up.
  const Contour2D top_simple = topOf(base);
  std::vector<TriMesh> pieces;
  // Few large pieces rather than the triangulation's slivers: a finger near the volume overlaps the
  // bounding boxes of a handful instead of dozens, each a narrow-phase test (the planner's largest
  // cost on a cup's contour). The union, and so every collision answer, is the same.
  for (const std::vector<int>& polygon : convexPartition(base)) {
    std::vector<Vec2> b, u;
    for (int i : polygon) b.push_back(base.points[i]), u.push_back(top_simple.points[i]);
    pieces.push_back(loft(b, u, 0.0, zmax));
  }
  return pieces;
}

TriMesh BoundingVolume::mesh() const {
  // Side walls from the contour and caps from its triangulation.
  Contour2D base = contour;
  base.makeCounterClockwise();
  TriMesh m;
  const int n = static_cast<int>(base.points.size());
  for (const auto& p : base.points) m.vertices.emplace_back(p.x(), p.y(), 0.0);
  for (const auto& p : topOf(base).points) m.vertices.emplace_back(p.x(), p.y(), zmax);
  for (const auto& t : triangulate(base)) {
    m.triangles.push_back({t[0], t[2], t[1]});
    m.triangles.push_back({n + t[0], n + t[1], n + t[2]});
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.triangles.push_back({i, j, n + j});
    m.triangles.push_back({i, n + j, n + i});
  }
  return m;
}

}  // namespace graspsim
