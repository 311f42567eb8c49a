#include "core/io/mesh_importer/canonical_hull.h"

#include <algorithm>
#include <array>
#include <numeric>

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/convex_hull_3.h>

namespace graspsim::mesh_importer {

namespace {

using Vertex = Mesh::Vertex_index;
using Triangle = std::array<int32_t, 3>;

// Each face's facet: faces that share an edge and lie exactly in one plane get one label (a
// union-find over the faces, resolved to each set's root).
std::vector<std::size_t> facetLabels(const Mesh& hull) {
  std::vector<std::size_t> parent(hull.number_of_faces());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::size_t f) {
    while (parent[f] != f) f = parent[f] = parent[parent[f]];
    return f;
  };
  for (auto e : hull.edges()) {
    const Halfedge h = hull.halfedge(e), o = hull.opposite(h);
    const Point &a = hull.point(hull.source(h)), &b = hull.point(hull.target(h));
    const Point &c = hull.point(hull.target(hull.next(h))), &d = hull.point(hull.target(hull.next(o)));
    if (CGAL::coplanar(a, b, c, d)) parent[root(hull.face(h).idx())] = root(hull.face(o).idx());
  }
  for (std::size_t f = 0; f < parent.size(); ++f) parent[f] = root(f);
  return parent;
}

// The corners of the facet that `start` borders, in the order of its halfedges (counter-clockwise
// seen from outside), beginning with start's source.
std::vector<Vertex> facetCorners(const Mesh& hull, const std::vector<std::size_t>& facet, Halfedge start) {
  const std::size_t label = facet[hull.face(start).idx()];
  auto inside = [&](Halfedge h) { return facet[hull.face(h).idx()] == label; };
  std::vector<Vertex> corners;
  Halfedge h = start;
  do {
    corners.push_back(hull.source(h));
    Halfedge next = hull.next(h);
    while (inside(hull.opposite(next))) next = hull.next(hull.opposite(next));  // across inner edges
    h = next;
  } while (h != start && corners.size() <= hull.number_of_vertices());
  return corners;
}

// Whether a fan from the first corner makes only proper triangles: no three consecutive corners
// in a line (a hull has none, but a corner on an edge would make a flat triangle).
bool fannable(const Mesh& hull, const std::vector<Vertex>& corners) {
  const std::size_t n = corners.size();
  for (std::size_t i = 0; i < n; ++i)
    if (CGAL::collinear(hull.point(corners[i]), hull.point(corners[(i + 1) % n]), hull.point(corners[(i + 2) % n])))
      return false;
  return true;
}

// Per facet, its border halfedge whose source is the smallest point (x, then y, then z).
std::vector<Halfedge> facetStarts(const Mesh& hull, const std::vector<std::size_t>& facet) {
  std::vector<Halfedge> start(hull.number_of_faces(), Mesh::null_halfedge());
  for (Halfedge h : hull.halfedges()) {
    if (facet[hull.face(h).idx()] == facet[hull.face(hull.opposite(h)).idx()]) continue;  // inner edge
    Halfedge& s = start[facet[hull.face(h).idx()]];
    if (s == Mesh::null_halfedge() || hull.point(hull.source(h)) < hull.point(hull.source(s))) s = h;
  }
  return start;
}

// The hull's triangles: each facet fanned from its smallest corner, or, for a facet that cannot
// be fanned, the triangles convex_hull_3 made of it.
std::vector<std::array<Vertex, 3>> canonicalTriangles(const Mesh& hull) {
  const std::vector<std::size_t> facet = facetLabels(hull);
  const std::vector<Halfedge> start = facetStarts(hull, facet);
  std::vector<std::array<Vertex, 3>> triangles;
  std::vector<bool> fanned(hull.number_of_faces(), false);
  for (std::size_t label = 0; label < start.size(); ++label) {
    if (start[label] == Mesh::null_halfedge()) continue;
    const std::vector<Vertex> corners = facetCorners(hull, facet, start[label]);
    if (!fannable(hull, corners)) continue;
    fanned[label] = true;
    for (std::size_t i = 1; i + 1 < corners.size(); ++i) triangles.push_back({corners[0], corners[i], corners[i + 1]});
  }
  for (Face f : hull.faces()) {
    if (fanned[facet[f.idx()]]) continue;
    const Halfedge h = hull.halfedge(f);
    triangles.push_back({hull.source(h), hull.target(h), hull.target(hull.next(h))});
  }
  return triangles;
}

// Triangles renumbered to the vertices' sorted order, each beginning at its smallest index (its
// winding kept), then sorted.
std::vector<Triangle> sortedTriangles(const std::vector<std::array<Vertex, 3>>& triangles,
                                      const std::vector<int32_t>& rank) {
  std::vector<Triangle> out;
  out.reserve(triangles.size());
  for (const auto& t : triangles) {
    Triangle r{rank[t[0].idx()], rank[t[1].idx()], rank[t[2].idx()]};
    std::rotate(r.begin(), std::min_element(r.begin(), r.end()), r.end());
    out.push_back(r);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

void appendCanonicalHull(std::vector<Point> points, mesh_wire::FlatMesh& out) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  Mesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  if (hull.number_of_faces() < 4) return;
  CGAL::Polygon_mesh_processing::triangulate_faces(hull);  // for the unfannable facets' fallback
  hull.collect_garbage();
  std::vector<Vertex> vertices(hull.vertices().begin(), hull.vertices().end());
  std::sort(vertices.begin(), vertices.end(), [&](Vertex a, Vertex b) { return hull.point(a) < hull.point(b); });
  std::vector<int32_t> rank(hull.number_of_vertices());
  const auto offset = static_cast<int32_t>(out.xyz.size() / 3);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Point& p = hull.point(vertices[i]);
    out.xyz.insert(out.xyz.end(), {p.x(), p.y(), p.z()});
    rank[vertices[i].idx()] = offset + static_cast<int32_t>(i);
  }
  for (const Triangle& t : sortedTriangles(canonicalTriangles(hull), rank))
    out.triangles.insert(out.triangles.end(), t.begin(), t.end());
}

}  // namespace graspsim::mesh_importer
