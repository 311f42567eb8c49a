#include "grasp/support/face_probability.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspsim {

namespace {

// Signed distance of q (on the face plane) to the polygon's boundary, > 0 inside; and the edge
// the object tips over when q is outside: the edge nearest q, among equals the one q is farthest
// beyond (at a corner both edges are nearest, and the object falls towards the steeper side).
struct EdgeChoice {
  double margin;
  int edge;
};

EdgeChoice nearestEdge(const HullFace& face, const Vec3& q) {
  const auto& poly = face.polygon;
  const size_t n = poly.size();
  double margin = std::numeric_limits<double>::infinity();
  int edge = 0;
  double best_dist = std::numeric_limits<double>::infinity(), best_beyond = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    const Vec3 &a = poly[i], &b = poly[(i + 1) % n];
    const Vec3 along = (b - a).normalized();
    const Vec3 inward = face.normal.cross(along);  // counter-clockwise seen from outside: inside is left
    const double inside = (q - a).dot(inward);
    margin = std::min(margin, inside);
    const double t = std::clamp((q - a).dot(along), 0.0, (b - a).norm());
    const double dist = (q - (a + t * along)).norm();
    const double scale = std::max(dist, 1e-300);
    if (dist < best_dist - 1e-12 * scale || (std::abs(dist - best_dist) <= 1e-12 * scale && -inside > best_beyond)) {
      best_dist = dist;
      best_beyond = -inside;
      edge = static_cast<int>(i);
    }
  }
  return {margin, edge};
}

// The face an unstable face tips onto: rotate about the tipping edge, away from the polygon, until
// the first hull point touches the table; the new down direction is the neighbour's normal.
int tippingTarget(const std::vector<HullFace>& faces, int f, int edge, const std::vector<Vec3>& pts, double tol) {
  const HullFace& face = faces[f];
  const Vec3& A = face.polygon[edge];
  const Vec3& B = face.polygon[(edge + 1) % face.polygon.size()];
  const Vec3 a = (B - A).normalized();
  const Vec3 down = face.normal;             // the table's direction, seen from the body
  const Vec3 out = a.cross(face.normal);     // in the face plane, away from the polygon
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& p : pts) {
    const Vec3 r = p - A;
    const double alpha = r.dot(out), beta = r.dot(down);  // beta <= 0: the body is above the table
    if (std::hypot(alpha, beta) <= tol) continue;         // on the edge itself
    // +0.0, never -0.0: atan2(-0.0, alpha < 0) would be -pi, a bogus "first" contact.
    const double lift = beta < 0 ? -beta : 0.0;
    best = std::min(best, std::atan2(lift, alpha));
  }
  const Vec3 landed = std::cos(best) * down + std::sin(best) * out;
  int target = -1;
  double best_dot = -2;
  for (int g = 0; g < static_cast<int>(faces.size()); ++g) {
    const double d = faces[g].normal.dot(landed);
    if (g != f && d > best_dot) best_dot = d, target = g;
  }
  return target;
}

}  // namespace

double solidAngle(const std::vector<Vec3>& polygon, const Vec3& eye) {
  double total = 0;
  for (size_t i = 1; i + 1 < polygon.size(); ++i) {
    const Vec3 a = polygon[0] - eye, b = polygon[i] - eye, c = polygon[i + 1] - eye;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    total += 2 * std::atan2(num, den);
  }
  return std::abs(total);
}

std::vector<FaceAnalysis> analyseFaces(const std::vector<HullFace>& faces, const std::vector<Vec3>& points,
                                       const Vec3& com, double min_margin) {
  // Tipping needs only the hull's vertices: inner points never touch the table first.
  std::vector<Vec3> hull_points;
  for (const HullFace& f : faces)
    for (int v : f.vertices) hull_points.push_back(points[v]);
  double size = 0;
  for (const Vec3& p : hull_points) size = std::max(size, (p - com).norm());
  const double tol = 1e-9 * size;
  const int n = static_cast<int>(faces.size());
  std::vector<FaceAnalysis> out(n);
  std::vector<int> edge(n, 0);
  for (int f = 0; f < n; ++f) {
    FaceAnalysis& a = out[f];
    a.height = faces[f].offset - faces[f].normal.dot(com);
    const Vec3 q = com + a.height * faces[f].normal;  // the COM's projection onto the face plane
    const EdgeChoice e = nearestEdge(faces[f], q);
    a.margin = e.margin;
    edge[f] = e.edge;
    a.stable = a.margin > std::max(min_margin, tol);
    // From the hull's own triangles, not the merged polygon: they tile the sphere around the COM
    // exactly, while merged polygons of nearly coplanar triangles may overlap a little.
    for (const auto& t : faces[f].triangles)
      a.solid_angle += solidAngle({points[t[0]], points[t[1]], points[t[2]]}, com);
  }
  for (int f = 0; f < n; ++f)
    if (!out[f].stable) out[f].tips_to = tippingTarget(faces, f, edge[f], hull_points, tol);
  // Follow each chain of tips. Every tip lowers the COM, so a chain that does not is broken
  // (round-off on a nearly balanced face); its share is then left out and the rest renormalised.
  double kept = 0;
  for (int f = 0; f < n; ++f) {
    int at = f;
    for (int steps = 0; at >= 0 && !out[at].stable && steps <= n; ++steps) {
      const int next = out[at].tips_to;
      at = next >= 0 && out[next].height < out[at].height - tol ? next : -1;
    }
    out[f].rests_on = at >= 0 && out[at].stable ? at : -1;
    if (out[f].rests_on >= 0) {
      out[out[f].rests_on].probability += out[f].solid_angle;
      kept += out[f].solid_angle;
    }
  }
  for (auto& a : out) a.probability = kept > 0 ? a.probability / kept : 0;
  return out;
}

}  // namespace graspsim
