// Triangle meshes ready to draw, and the tessellation of every scene shape into one.
// Kept apart from core's TriMesh because drawing wants per-corner normals (flat faces stay flat,
// round surfaces look round) and float storage, while collision and inertia want shared vertices.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"
#include "core/scene/geometry.h"

namespace graspsim::render {

struct RenderMesh {
  std::vector<Eigen::Vector3f> positions;  // (nvertex) [m] in the geometry frame
  std::vector<Eigen::Vector3f> normals;    // (nvertex) unit outward normals, same frame
  std::vector<std::uint32_t> indices;      // (3 x ntriangle) counter-clockwise seen from outside

  size_t numTriangles() const { return indices.size() / 3; }
};

struct TessellationOptions {
  // Segments around a circle (spheres, cylinders, capsules). 64 keeps an inscribed polygon's area
  // within 0.2% of the circle's, so silhouettes measured by vision match the declared sizes.
  int circle_segments = 64;
  // Faces of an imported mesh meeting at more than this angle keep a hard edge [rad].
  double crease_angle = 0.7;
};

// The drawable surface of a shape in its own geometry frame. Boxes have flat faces; spheres,
// cylinder sides and capsules smooth normals; meshes smooth normals except across creases.
// Degenerate (zero-area) mesh triangles are dropped: they cover no pixel and have no normal.
RenderMesh tessellate(const Shape& shape, const TessellationOptions& options = {});

RenderMesh tessellateBox(const Eigen::Vector3d& size);
RenderMesh tessellateSphere(double radius, int segments);
RenderMesh tessellateCylinder(double radius, double length, int segments);
RenderMesh tessellateCapsule(double radius, double length, int segments);
RenderMesh tessellateTriMesh(const TriMesh& mesh, double crease_angle);

}  // namespace graspsim::render
