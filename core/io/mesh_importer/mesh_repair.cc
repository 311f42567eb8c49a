// The repair, in the order each step needs the one before: the triangle soup is cleaned
// (identical points merged, triangles with repeated corners and duplicates removed) and oriented
// (points duplicated where the surface is not manifold or not orientable), then made a halfedge
// mesh on which degenerate (zero-area) faces are removed, borders stitched, non-manifold vertices
// split and small holes filled. Several parts, all closed and not intersecting, are oriented to
// bound a volume (nested shells become cavities); otherwise each part is oriented outward on its
// own (by a heuristic for open parts), and the open parts' mass comes from their convex hull.
#include "core/io/mesh_importer/mesh_repair.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include "core/io/mesh_importer/canonical_hull.h"
#include "core/io/mesh_importer/cgal_mesh.h"
#include "core/mesh/tri_mesh.h"

namespace graspsim::mesh_importer {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Polygon = std::vector<std::size_t>;

// A hole is filled when it has at most this many edges (hole filling is cubic in them) and its
// bounding box diagonal is at most this fraction of its part's: a punched hole or a missing cap,
// not the rim of a surface that was never meant to be closed (a sheet, a bowl).
constexpr std::size_t kMaxHoleEdges = 2000;
constexpr double kMaxHoleFraction = 0.5;

struct Soup {
  std::vector<Point> points;
  std::vector<Polygon> polygons;
};

Soup toSoup(const mesh_wire::FlatMesh& raw) {
  Soup s;
  const std::size_t nv = raw.xyz.size() / 3;
  s.points.reserve(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const double* p = &raw.xyz[3 * i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw std::runtime_error("vertex " + std::to_string(i) + " is not finite (NaN or Inf)");
    s.points.emplace_back(p[0], p[1], p[2]);
  }
  s.polygons.reserve(raw.triangles.size() / 3);
  for (std::size_t t = 0; t + 2 < raw.triangles.size(); t += 3) {
    Polygon poly;
    for (int k = 0; k < 3; ++k) {
      const int32_t v = raw.triangles[t + k];
      if (v < 0 || static_cast<std::size_t>(v) >= nv)
        throw std::runtime_error("triangle " + std::to_string(t / 3) + " uses vertex index " + std::to_string(v) +
                                 ", but the file has " + std::to_string(nv) + " vertices");
      poly.push_back(static_cast<std::size_t>(v));
    }
    s.polygons.push_back(std::move(poly));
  }
  return s;
}

// graspsim's own count of boundary, non-manifold and misoriented edges of the soup as it is.
MeshTopology soupTopology(const Soup& s) {
  TriMesh m;
  for (const Point& p : s.points) m.vertices.emplace_back(p.x(), p.y(), p.z());
  for (const Polygon& poly : s.polygons)
    m.triangles.push_back({static_cast<int>(poly[0]), static_cast<int>(poly[1]), static_cast<int>(poly[2])});
  return analyzeTopology(m);
}

double diagonal(const CGAL::Bbox_3& b) {
  const double dx = b.xmax() - b.xmin(), dy = b.ymax() - b.ymin(), dz = b.zmax() - b.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Per face (by index), its connected component; returns the number of components.
std::size_t labelParts(Mesh& mesh, std::vector<std::size_t>& part_of_face) {
  auto [map, fresh] = mesh.add_property_map<Face, std::size_t>("f:graspsim_part", 0);
  const std::size_t n = PMP::connected_components(mesh, map);
  part_of_face.assign(mesh.number_of_faces() + mesh.number_of_removed_faces(), 0);
  for (Face f : mesh.faces()) part_of_face[f.idx()] = map[f];
  mesh.remove_property_map(map);
  return n;
}

void fillSmallHoles(Mesh& mesh, MeshRepairReport& report) {
  std::vector<Halfedge> cycles;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(cycles));
  if (cycles.empty()) return;
  std::vector<std::size_t> part_of_face;
  std::vector<CGAL::Bbox_3> part_box(labelParts(mesh, part_of_face));
  for (Face f : mesh.faces())
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) part_box[part_of_face[f.idx()]] += mesh.point(v).bbox();
  std::vector<std::pair<Halfedge, std::size_t>> small;  // border halfedge, its part
  for (Halfedge h : cycles) {
    CGAL::Bbox_3 hole;
    std::size_t edges = 0;
    for (Halfedge e : CGAL::halfedges_around_face(h, mesh)) {
      hole += mesh.point(mesh.target(e)).bbox();
      ++edges;
    }
    const std::size_t part = part_of_face[mesh.face(mesh.opposite(h)).idx()];
    if (edges <= kMaxHoleEdges && diagonal(hole) <= kMaxHoleFraction * diagonal(part_box[part])) small.emplace_back(h, part);
    else ++report.holes_left;
  }
  for (const auto& [h, part] : small) {
    std::vector<Face> patch;
    PMP::triangulate_hole(mesh, h, std::back_inserter(patch), CGAL::parameters::use_delaunay_triangulation(true));
    if (patch.empty()) ++report.holes_left;
    else ++report.holes_filled;
  }
}

// The soup steps: merge, drop bad triangles, make it orientable and manifold.
Mesh soupToMesh(Soup& s, MeshRepairReport& report) {
  const std::size_t points_read = s.points.size(), triangles_read = s.polygons.size();
  PMP::repair_polygon_soup(s.points, s.polygons);
  report.merged_vertices = points_read - s.points.size();
  report.removed_triangles = triangles_read - s.polygons.size();
  const MeshTopology before = soupTopology(s);
  report.boundary_edges_before = before.boundary_edges;
  report.nonmanifold_edges_before = before.nonmanifold_edges;
  report.misoriented_edges_before = before.misoriented_edges;
  const std::size_t points_merged = s.points.size();
  PMP::orient_polygon_soup(s.points, s.polygons);
  report.split_vertices = s.points.size() - points_merged;
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(s.points, s.polygons, mesh);
  return mesh;
}

// The halfedge steps; leaves the mesh without removed elements.
void repairSurface(Mesh& mesh, MeshRepairReport& report) {
  const std::size_t faces_before = mesh.number_of_faces();
  PMP::remove_degenerate_faces(mesh);
  mesh.collect_garbage();
  report.removed_triangles += faces_before - std::min<std::size_t>(faces_before, mesh.number_of_faces());
  report.stitched_edges = PMP::stitch_borders(mesh);
  report.split_vertices += PMP::duplicate_non_manifold_vertices(mesh);
  fillSmallHoles(mesh, report);
  mesh.collect_garbage();
}

// Signed volume of the faces of one part about `ref` (positive: outward oriented when closed).
double partVolume(const Mesh& mesh, const std::vector<Face>& faces, const Point& ref) {
  double volume = 0;
  for (Face f : faces) {
    Halfedge h = mesh.halfedge(f);
    const Point &a = mesh.point(mesh.source(h)), &b = mesh.point(mesh.target(h)),
                &c = mesh.point(mesh.target(mesh.next(h)));
    volume += CGAL::scalar_product(a - ref, CGAL::cross_product(b - ref, c - ref)) / 6.0;
  }
  return volume;
}

// Each part on its own outward (for open parts: positive volume about the part's vertex centroid).
void orientPartsOutward(Mesh& mesh, const std::vector<std::vector<Face>>& parts) {
  for (const auto& faces : parts) {
    double x = 0, y = 0, z = 0;
    std::size_t n = 0;
    for (Face f : faces)
      for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
        x += mesh.point(v).x(), y += mesh.point(v).y(), z += mesh.point(v).z();
        ++n;
      }
    const Point centroid(x / n, y / n, z / n);
    if (partVolume(mesh, faces, centroid) < 0) PMP::reverse_face_orientations(faces, mesh);
  }
}

std::vector<std::vector<Face>> partsOf(Mesh& mesh) {
  std::vector<std::size_t> part_of_face;
  std::vector<std::vector<Face>> parts(labelParts(mesh, part_of_face));
  for (Face f : mesh.faces()) parts[part_of_face[f.idx()]].push_back(f);
  return parts;
}

bool partIsClosed(const Mesh& mesh, const std::vector<Face>& faces) {
  for (Face f : faces)
    for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      if (mesh.is_border(mesh.opposite(h))) return false;
  return true;
}

void appendFaces(const Mesh& mesh, const std::vector<Face>& faces, mesh_wire::FlatMesh& out) {
  std::vector<int32_t> index(mesh.number_of_vertices(), -1);
  for (Face f : faces)
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      int32_t& i = index[v.idx()];
      if (i < 0) {
        i = static_cast<int32_t>(out.xyz.size() / 3);
        out.xyz.insert(out.xyz.end(), {mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()});
      }
      out.triangles.push_back(i);
    }
}

std::vector<Face> allFaces(const Mesh& mesh) { return {mesh.faces().begin(), mesh.faces().end()}; }

// The convex hull of the open parts' vertices, appended to `out` (nothing when they span no volume).
void appendHull(const Mesh& mesh, const std::vector<std::vector<Face>>& open_parts, mesh_wire::FlatMesh& out) {
  std::vector<Point> points;
  for (const auto& faces : open_parts)
    for (Face f : faces)
      for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) points.push_back(mesh.point(v));
  appendCanonicalHull(std::move(points), out);
}

// Orientation, and the mass solid when some part is open.
void finish(Mesh& mesh, mesh_wire::Imported& out) {
  MeshRepairReport& report = out.repair;
  const auto parts = partsOf(mesh);
  std::vector<std::vector<Face>> closed, open;
  for (const auto& faces : parts) (partIsClosed(mesh, faces) ? closed : open).push_back(faces);
  report.parts = parts.size();
  report.open_parts = open.size();
  for (Halfedge h : mesh.halfedges()) report.boundary_edges_after += mesh.is_border(h);
  // Nesting needs the parts to be free of intersections (checked only when it matters: several
  // parts, all closed); a single closed part is oriented exactly by its signed volume.
  const bool nestable = open.empty() && closed.size() > 1;
  report.self_intersecting = nestable && PMP::does_self_intersect(mesh);
  if (nestable && !report.self_intersecting) PMP::orient_to_bound_a_volume(mesh);
  else orientPartsOutward(mesh, parts);
  appendFaces(mesh, allFaces(mesh), out.surface);
  if (open.empty()) return;
  report.mass_from_hull = 1;
  for (const auto& faces : closed) appendFaces(mesh, faces, out.mass_solid);
  appendHull(mesh, open, out.mass_solid);
}

}  // namespace

mesh_wire::Imported repairMesh(const mesh_wire::FlatMesh& raw) {
  const auto start = std::chrono::steady_clock::now();
  mesh_wire::Imported out;
  out.repair.input_vertices = raw.xyz.size() / 3;
  out.repair.input_triangles = raw.triangles.size() / 3;
  Soup soup = toSoup(raw);
  Mesh mesh = soupToMesh(soup, out.repair);
  repairSurface(mesh, out.repair);
  if (mesh.number_of_faces() == 0)
    throw std::runtime_error("no triangles left after repair (all " + std::to_string(out.repair.input_triangles) +
                             " were degenerate or duplicates)");
  finish(mesh, out);
  out.repair.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace graspsim::mesh_importer
