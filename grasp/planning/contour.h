// 2D polygons in the table plane [m]: the object's back-projected contour and its cross-sections.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace graspsim {

using Vec2 = Eigen::Vector2d;

// A simple polygon, counter-clockwise, without repeating the first vertex.
struct Contour2D {
  std::vector<Vec2> points;

  double signedArea() const;  // > 0 for counter-clockwise
  double area() const;
  Vec2 centroid() const;      // of the enclosed region
  bool contains(const Vec2& p) const;
  void makeCounterClockwise();
  size_t size() const { return points.size(); }
};

// The first point where the ray o + s d (s > 0) crosses the polygon boundary.
struct RayHit {
  double s = 0;          // distance along the (unit) direction
  Vec2 point;
  Vec2 outward_normal;   // unit, of the edge that was hit
  size_t edge = 0;
};
std::optional<RayHit> firstHit(const Contour2D& c, const Vec2& origin, const Vec2& unit_direction);

// Douglas-Peucker simplification of the closed polygon to within `tolerance` [m].
Contour2D simplify(const Contour2D& c, double tolerance);
// Triangles (vertex index triples) covering the polygon (ear clipping; the polygon must be simple).
std::vector<std::array<int, 3>> triangulate(const Contour2D& c);
// Convex polygons (counter-clockwise vertex index loops) covering the polygon without overlap:
// its triangulation with every diagonal removed whose two sides together stay convex
// (Hertel-Mehlhorn: at most four times the fewest pieces possible). Zero-area triangles are left out.
std::vector<std::vector<int>> convexPartition(const Contour2D& c);
// Convex hull (counter-clockwise).
Contour2D convexHull(const std::vector<Vec2>& points);
// Scale about a centre: every point moves towards `centre` by the factor (1 - k) of its distance.
Contour2D scaledTowards(const Contour2D& c, const Vec2& centre, double k);
// Distance from a point to the polygon boundary.
double boundaryDistance(const Contour2D& c, const Vec2& p);

inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace graspsim
