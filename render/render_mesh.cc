#include "render/render_mesh.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/common/error.h"
#include "core/common/math.h"

namespace graspsim::render {

namespace {

using Eigen::Vector3f;

// One ring of a surface of revolution about z: radius rho at height z, with the outward normal
// (n_rho, n_z) in the meridian plane.
struct Ring {
  double rho, z, n_rho, n_z;
};

// Appends the band between two rings, revolved in `segments` steps. Rings are listed along the
// profile so that (profile direction) x (direction of increasing angle) points outward; this keeps
// triangles counter-clockwise seen from outside. Triangles collapsing at the axis are skipped.
void revolveBand(const Ring& a, const Ring& b, int segments, RenderMesh& out) {
  const auto base = static_cast<std::uint32_t>(out.positions.size());
  for (int j = 0; j <= segments; ++j) {
    // j == segments repeats j == 0 exactly, so the seam has no crack.
    const double phi = 2 * kPi * (j % segments) / segments;
    const double c = std::cos(phi), s = std::sin(phi);
    for (const Ring* r : {&a, &b}) {
      out.positions.emplace_back(static_cast<float>(r->rho * c), static_cast<float>(r->rho * s),
                                 static_cast<float>(r->z));
      out.normals.emplace_back(static_cast<float>(r->n_rho * c), static_cast<float>(r->n_rho * s),
                               static_cast<float>(r->n_z));
    }
  }
  for (int j = 0; j < segments; ++j) {
    const std::uint32_t a0 = base + 2 * j, b0 = a0 + 1, a1 = a0 + 2, b1 = a0 + 3;
    if (b.rho > 0) out.indices.insert(out.indices.end(), {a0, b0, b1});
    if (a.rho > 0) out.indices.insert(out.indices.end(), {a0, b1, a1});
  }
}

// Rings of a sphere's arc from polar angle theta0 to theta1 (0 = +z pole), centred at height z0.
void revolveArc(double radius, double z0, double theta0, double theta1, int steps, int segments, RenderMesh& out) {
  auto ring = [&](int i) {
    const double theta = theta0 + (theta1 - theta0) * i / steps;
    // Exact zero at the poles keeps the collapsed triangles recognisable (sin(pi) is 1.2e-16).
    double s = std::sin(theta);
    if (std::abs(s) < 1e-12) s = 0;
    const double c = std::cos(theta);
    return Ring{radius * s, z0 + radius * c, s, c};
  };
  for (int i = 0; i < steps; ++i) revolveBand(ring(i), ring(i + 1), segments, out);
}

int checkedSegments(int segments) {
  GRASPSIM_CHECK(segments >= 8 && segments <= 1024, "circle_segments must be in 8..1024");
  return segments + segments % 2;  // even, so hemispheres split at the equator
}

}  // namespace

RenderMesh tessellateBox(const Eigen::Vector3d& size) {
  RenderMesh out;
  const Eigen::Vector3f h = (0.5 * size).cast<float>();
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {+1, -1}) {
      Vector3f n = Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      // Tangents with t1 x t2 = n, so corners listed (-,-) (+,-) (+,+) (-,+) run counter-clockwise.
      int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      if (sign < 0) std::swap(a1, a2);
      const auto base = static_cast<std::uint32_t>(out.positions.size());
      for (auto [s1, s2] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        Vector3f p = n.cwiseProduct(h);
        p[a1] = s1 * h[a1];
        p[a2] = s2 * h[a2];
        out.positions.push_back(p);
        out.normals.push_back(n);
      }
      out.indices.insert(out.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  return out;
}

RenderMesh tessellateSphere(double radius, int segments) {
  segments = checkedSegments(segments);
  RenderMesh out;
  revolveArc(radius, 0, 0, kPi, segments / 2, segments, out);
  return out;
}

RenderMesh tessellateCylinder(double radius, double length, int segments) {
  segments = checkedSegments(segments);
  const double h = 0.5 * length;
  RenderMesh out;
  // Separate rings at the rims give the caps and the side their own normals (a hard edge).
  revolveBand({0, h, 0, 1}, {radius, h, 0, 1}, segments, out);
  revolveBand({radius, h, 1, 0}, {radius, -h, 1, 0}, segments, out);
  revolveBand({radius, -h, 0, -1}, {0, -h, 0, -1}, segments, out);
  return out;
}

RenderMesh tessellateCapsule(double radius, double length, int segments) {
  segments = checkedSegments(segments);
  const double h = 0.5 * length;
  const int quarter = std::max(segments / 4, 2);  // rings per hemisphere
  RenderMesh out;
  revolveArc(radius, h, 0, 0.5 * kPi, quarter, segments, out);
  if (length > 0) revolveBand({radius, h, 1, 0}, {radius, -h, 1, 0}, segments, out);
  revolveArc(radius, -h, 0.5 * kPi, kPi, quarter, segments, out);
  return out;
}

RenderMesh tessellateTriMesh(const TriMesh& mesh, double crease_angle) {
  // Face normals (length = twice the area, so larger faces weigh more in the vertex average).
  const size_t nt = mesh.triangles.size();
  std::vector<Vec3> face_n(nt);
  std::vector<std::vector<int>> faces_of_vertex(mesh.vertices.size());
  for (size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    face_n[t] = (b - a).cross(c - a);
    for (int k : tri) faces_of_vertex[k].push_back(static_cast<int>(t));
  }
  const double cos_crease = std::cos(crease_angle);
  RenderMesh out;
  out.positions.reserve(3 * nt);
  out.normals.reserve(3 * nt);
  out.indices.reserve(3 * nt);
  for (size_t t = 0; t < nt; ++t) {
    const double area2 = face_n[t].norm();
    if (!(area2 > 0)) continue;
    const Vec3 n_t = face_n[t] / area2;
    for (int k : mesh.triangles[t]) {
      // Average only over neighbours on the same side of a crease, so edges of boxes stay sharp.
      Vec3 n = Vec3::Zero();
      for (int f : faces_of_vertex[k]) {
        const double len = face_n[f].norm();
        if (len > 0 && face_n[f].dot(n_t) >= cos_crease * len) n += face_n[f];
      }
      n = n.norm() > 0 ? n.normalized() : n_t;
      out.indices.push_back(static_cast<std::uint32_t>(out.positions.size()));
      out.positions.push_back(mesh.vertices[k].cast<float>());
      out.normals.push_back(n.cast<float>());
    }
  }
  return out;
}

RenderMesh tessellate(const Shape& shape, const TessellationOptions& options) {
  return std::visit(
      [&](const auto& s) -> RenderMesh {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, BoxShape>) return tessellateBox(s.size);
        else if constexpr (std::is_same_v<T, SphereShape>) return tessellateSphere(s.radius, options.circle_segments);
        else if constexpr (std::is_same_v<T, CylinderShape>)
          return tessellateCylinder(s.radius, s.length, options.circle_segments);
        else if constexpr (std::is_same_v<T, CapsuleShape>)
          return tessellateCapsule(s.radius, s.length, options.circle_segments);
        else {
          GRASPSIM_CHECK(s.mesh != nullptr, "mesh geometry without a mesh");
          return tessellateTriMesh(*s.mesh, options.crease_angle);
        }
      },
      shape);
}

}  // namespace graspsim::render
