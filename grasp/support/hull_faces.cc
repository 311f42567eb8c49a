#include "grasp/support/hull_faces.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "grasp/quality/convex_hull.h"

namespace graspsim {

namespace {

struct FacetInfo {
  Vec3 normal;
  double offset;  // plane normal·x = offset
  double area;
  std::array<int, 3> v;
};

struct Group {
  Vec3 normal, weighted_normal = Vec3::Zero();
  double offset;
  std::set<int> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// Counter-clockwise convex hull of 2D points (Andrew's monotone chain); points on an edge, up to
// `eps` of cross product, are dropped so the polygon has only true corners.
std::vector<int> convexPolygon(const std::vector<Eigen::Vector2d>& p, double eps) {
  std::vector<int> order(p.size());
  for (size_t i = 0; i < p.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return p[a].x() < p[b].x() || (p[a].x() == p[b].x() && p[a].y() < p[b].y());
  });
  auto cross = [&](int o, int a, int b) {
    const Eigen::Vector2d u = p[a] - p[o], w = p[b] - p[o];
    return u.x() * w.y() - u.y() * w.x();
  };
  std::vector<int> hull(2 * order.size());
  size_t k = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const size_t start = k;
    for (size_t s = 0; s < order.size(); ++s) {
      const int i = pass == 0 ? order[s] : order[order.size() - 1 - s];
      while (k >= start + 2 && cross(hull[k - 2], hull[k - 1], i) <= eps) --k;
      hull[k++] = i;
    }
    --k;  // the last point of each chain starts the other
  }
  hull.resize(k);
  return hull;
}

HullFace makeFace(const Group& g, const std::vector<Vec3>& points, double eps_area) {
  HullFace face;
  face.normal = g.weighted_normal.normalized();
  // The supporting plane with that normal: touches the face's highest point, nothing beyond it.
  face.offset = -std::numeric_limits<double>::infinity();
  for (int i : g.vertices) face.offset = std::max(face.offset, face.normal.dot(points[i]));
  face.vertices.assign(g.vertices.begin(), g.vertices.end());
  face.triangles = g.triangles;
  const Vec3 u = face.normal.unitOrthogonal(), w = face.normal.cross(u);  // (u, w, normal) right-handed
  std::vector<Eigen::Vector2d> flat;
  for (int i : face.vertices) flat.emplace_back(u.dot(points[i]), w.dot(points[i]));
  for (int i : convexPolygon(flat, eps_area)) {
    const Vec3& q = points[face.vertices[i]];
    face.polygon.push_back(q - (face.normal.dot(q) - face.offset) * face.normal);
  }
  const auto& poly = face.polygon;
  for (size_t i = 1; i + 1 < poly.size(); ++i)
    face.area += 0.5 * (poly[i] - poly[0]).cross(poly[i + 1] - poly[0]).dot(face.normal);
  return face;
}

}  // namespace

std::vector<HullFace> hullFaces(const std::vector<Vec3>& points, const HullFaceTolerances& tol) {
  MatX P(3, static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i) P.col(static_cast<Eigen::Index>(i)) = points[i];
  const ConvexHull hull = convexHull(P);
  if (!hull.ok()) throw std::invalid_argument("hullFaces: no 3D hull (" + hull.message + ")");

  std::vector<FacetInfo> facets;
  for (const HullFacet& f : hull.facets) {
    if (f.vertices.size() != 3) continue;  // triangulated output: always 3
    FacetInfo fi{f.normal.head<3>(), -f.offset, 0, {f.vertices[0], f.vertices[1], f.vertices[2]}};
    fi.area = 0.5 * (points[fi.v[1]] - points[fi.v[0]]).cross(points[fi.v[2]] - points[fi.v[0]]).norm();
    facets.push_back(fi);
  }
  // Largest first, so each face's plane is set by its best-conditioned triangle.
  std::sort(facets.begin(), facets.end(), [](const FacetInfo& a, const FacetInfo& b) { return a.area > b.area; });
  const double cos_tol = std::cos(tol.angle);
  std::vector<Group> groups;
  for (const FacetInfo& f : facets) {
    Group* home = nullptr;
    for (Group& g : groups) {
      if (g.normal.dot(f.normal) < cos_tol) continue;
      bool near = true;
      for (int v : f.v) near = near && std::abs(g.normal.dot(points[v]) - g.offset) <= tol.distance;
      if (near) {
        home = &g;
        break;
      }
    }
    if (!home) {
      groups.push_back({f.normal, Vec3::Zero(), f.offset, {}, {}});
      home = &groups.back();
    }
    home->weighted_normal += f.area * f.normal;
    home->vertices.insert(f.v.begin(), f.v.end());
    home->triangles.push_back(f.v);
  }

  double size = 0;
  for (const Vec3& p : points) size = std::max(size, (p - points[0]).norm());
  std::vector<HullFace> faces;
  for (Group& g : groups) {
    if (g.weighted_normal.norm() <= 0) g.weighted_normal = g.normal;  // only zero-area slivers
    HullFace face = makeFace(g, points, 1e-12 * size * size);
    if (face.polygon.size() >= 3 && face.area > 0) faces.push_back(std::move(face));
  }
  std::sort(faces.begin(), faces.end(), [](const HullFace& a, const HullFace& b) { return a.area > b.area; });
  return faces;
}

}  // namespace graspsim
