#include "assets/generator/object_shapes.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"

namespace graspsim::objectgen {

namespace {

double radians(double deg) { return deg * kPi / 180.0; }

// Fans a planar convex polygon and orients every triangle away from the origin. Only valid for
// convex solids that contain the origin, which is exactly what the boxes are; it saves hand-
// deriving the winding of 26 faces.
void addOutwardPolygon(TriMesh& mesh, const std::vector<int>& polygon) {
  Vec3 centre = Vec3::Zero();
  for (int i : polygon) centre += mesh.vertices[i];
  centre /= static_cast<double>(polygon.size());
  const Vec3 normal = (mesh.vertices[polygon[1]] - mesh.vertices[polygon[0]])
                          .cross(mesh.vertices[polygon[2]] - mesh.vertices[polygon[0]]);
  const bool flip = normal.dot(centre) < 0;
  for (size_t k = 1; k + 1 < polygon.size(); ++k) {
    if (flip) mesh.triangles.push_back({polygon[0], polygon[k + 1], polygon[k]});
    else mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
  }
}

}  // namespace

TriMesh loft(const Vec3& start_pole, const std::vector<Ring>& rings, const Vec3& end_pole) {
  GRASPSIM_CHECK(!rings.empty(), "loft needs at least one ring");
  const int n = static_cast<int>(rings.front().size());
  GRASPSIM_CHECK(n >= 3, "loft rings need at least 3 points");
  TriMesh mesh;
  mesh.vertices.push_back(start_pole);
  for (const Ring& ring : rings) {
    GRASPSIM_CHECK(static_cast<int>(ring.size()) == n, "loft rings must all have the same size");
    mesh.vertices.insert(mesh.vertices.end(), ring.begin(), ring.end());
  }
  const int end = static_cast<int>(mesh.vertices.size());
  mesh.vertices.push_back(end_pole);

  // Vertex j of ring k; j wraps so the seam reuses the first column instead of duplicating it.
  auto at = [n](int k, int j) { return 1 + k * n + (j % n); };
  const int last = static_cast<int>(rings.size()) - 1;
  for (int j = 0; j < n; ++j) mesh.triangles.push_back({0, at(0, j + 1), at(0, j)});
  for (int k = 0; k < last; ++k) {
    for (int j = 0; j < n; ++j) {
      mesh.triangles.push_back({at(k, j), at(k, j + 1), at(k + 1, j + 1)});
      mesh.triangles.push_back({at(k, j), at(k + 1, j + 1), at(k + 1, j)});
    }
  }
  for (int j = 0; j < n; ++j) mesh.triangles.push_back({end, at(last, j), at(last, j + 1)});
  return mesh;
}

Profile& Profile::to(double r, double z) {
  const Vec2 p(r, z);
  if ((p - points_.back()).norm() > 1e-12) points_.push_back(p);
  return *this;
}

Profile& Profile::arc(double cr, double cz, double radius, double deg0, double deg1, int steps) {
  for (int k = 0; k <= steps; ++k) {
    const double a = radians(deg0 + (deg1 - deg0) * k / steps);
    to(cr + radius * std::cos(a), cz + radius * std::sin(a));
  }
  return *this;
}

Profile& Profile::ease(double r, double z, int steps) {
  const Vec2 from = points_.back();
  for (int k = 1; k <= steps; ++k) {
    const double u = static_cast<double>(k) / steps;
    const double w = 0.5 - 0.5 * std::cos(kPi * u);  // 0 -> 1 with zero slope at both ends
    to(from.x() + (r - from.x()) * w, from.y() + (z - from.y()) * u);
  }
  return *this;
}

TriMesh lathe(const Profile& profile, int segments) {
  const std::vector<Vec2>& p = profile.points();
  GRASPSIM_CHECK(p.size() >= 3, "lathe profile needs at least 3 points");
  GRASPSIM_CHECK(p.front().x() == 0.0 && p.back().x() == 0.0, "lathe profile must start and end on the axis");
  std::vector<Ring> rings;
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    GRASPSIM_CHECK(p[i].x() > 0.0, "lathe profile may touch the axis only at its ends");
    Ring ring;
    for (int j = 0; j < segments; ++j) {
      const double a = 2.0 * kPi * j / segments;
      ring.push_back({p[i].x() * std::cos(a), p[i].x() * std::sin(a), p[i].y()});
    }
    rings.push_back(std::move(ring));
  }
  return loft({0, 0, p.front().y()}, rings, {0, 0, p.back().y()});
}

TriMesh uvSphere(double radius, int stacks, int segments) {
  std::vector<Ring> rings;
  for (int i = 1; i < stacks; ++i) {
    const double polar = kPi * (1.0 - static_cast<double>(i) / stacks);  // from the south pole up
    Ring ring;
    for (int j = 0; j < segments; ++j) {
      const double a = 2.0 * kPi * j / segments;
      ring.push_back(radius * Vec3(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar)));
    }
    rings.push_back(std::move(ring));
  }
  return loft({0, 0, -radius}, rings, {0, 0, radius});
}

TriMesh box(const Vec3& size) {
  TriMesh mesh;
  // Corner c has coordinate bit k set when it lies on the + side of axis k.
  for (int c = 0; c < 8; ++c) {
    Vec3 v;
    for (int k = 0; k < 3; ++k) v[k] = ((c >> k) & 1 ? 0.5 : -0.5) * size[k];
    mesh.vertices.push_back(v);
  }
  for (int axis = 0; axis < 3; ++axis) {
    const int u = 1 << ((axis + 1) % 3), v = 1 << ((axis + 2) % 3);
    for (int side = 0; side < 2; ++side) {
      const int base = side << axis;
      addOutwardPolygon(mesh, {base, base | u, base | u | v, base | v});
    }
  }
  return mesh;
}

TriMesh chamferedBox(const Vec3& size, double bevel) {
  GRASPSIM_CHECK(bevel > 0 && 2 * bevel < size.minCoeff(), "chamfer must be positive and fit the box");
  TriMesh mesh;
  // Each corner c splits into three vertices, one on each face meeting there: vertex (c, axis) lies
  // on the face normal to `axis`, pulled in by the bevel along the two other axes.
  auto at = [](int corner, int axis) { return corner * 3 + axis; };
  for (int c = 0; c < 8; ++c) {
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 v;
      for (int k = 0; k < 3; ++k) {
        const double half = 0.5 * size[k] - (k == axis ? 0.0 : bevel);
        v[k] = ((c >> k) & 1) ? half : -half;
      }
      mesh.vertices.push_back(v);
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    const int ub = (axis + 1) % 3, vb = (axis + 2) % 3, u = 1 << ub, v = 1 << vb;
    // The two faces normal to `axis`.
    for (int side = 0; side < 2; ++side) {
      const int b = side << axis;
      addOutwardPolygon(mesh, {at(b, axis), at(b | u, axis), at(b | u | v, axis), at(b | v, axis)});
    }
    // The four chamfer strips along edges parallel to `axis`, between the u-face and the v-face.
    for (int corner = 0; corner < 8; ++corner) {
      if ((corner >> axis) & 1) continue;  // visit each edge once, from its - end
      const int other = corner | (1 << axis);
      addOutwardPolygon(mesh, {at(corner, ub), at(other, ub), at(other, vb), at(corner, vb)});
    }
  }
  for (int c = 0; c < 8; ++c) addOutwardPolygon(mesh, {at(c, 0), at(c, 1), at(c, 2)});
  return mesh;
}

TriMesh sweep(const SweepSpec& spec) {
  GRASPSIM_CHECK(spec.stations.size() >= 2, "sweep needs at least two stations");
  std::vector<Ring> rings;
  for (double s : spec.stations) {
    // Tangent by a small central difference (one-sided at the ends), so callers only describe
    // the centreline and never its derivative.
    const double h = 1e-4;
    const double s0 = std::max(0.0, s - h), s1 = std::min(1.0, s + h);
    const Vec3 t = (spec.path(s1) - spec.path(s0)).normalized();
    const Vec3 b = (spec.binormal_hint - spec.binormal_hint.dot(t) * t).normalized();
    const Vec3 n = b.cross(t);
    const Vec3 centre = spec.path(s);
    Ring ring;
    for (int j = 0; j < spec.segments; ++j) {
      const Vec2 q = spec.section(s, 2.0 * kPi * j / spec.segments);
      ring.push_back(centre + q.x() * n + q.y() * b);
    }
    rings.push_back(std::move(ring));
  }
  // Flat caps: the fan centre is the ring's centroid, which lies in the ring's plane.
  auto centroid = [](const Ring& ring) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : ring) c += p;
    return Vec3(c / static_cast<double>(ring.size()));
  };
  return loft(centroid(rings.front()), rings, centroid(rings.back()));
}

std::vector<double> uniformStations(int n) {
  std::vector<double> s;
  for (int i = 0; i <= n; ++i) s.push_back(static_cast<double>(i) / n);
  return s;
}

}  // namespace graspsim::objectgen
