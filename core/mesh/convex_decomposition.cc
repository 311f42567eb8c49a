#include "core/mesh/convex_decomposition.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <libqhull_r/qhull_ra.h>

namespace graspsim {

namespace {

// The part of one surface triangle inside a cell.
struct Polygon {
  std::vector<Vec3> corners;
  int triangle = -1;
};

// The solid inside an axis-aligned cell.
struct Cell {
  Eigen::AlignedBox3d box;
  std::vector<Polygon> polygons;
  ConvexPiece piece;
};

// The solid and the outward planes of its triangles.
struct Solid {
  const TriMesh& mesh;
  std::vector<Vec3> normal;  // (ntriangle) unit, outward
};

// Where the segment a-b crosses the plane x[axis] = value, computed from the endpoint that comes
// first in lexicographic order so both triangles of a shared edge get the same bits.
Vec3 crossing(const Vec3& a, const Vec3& b, int axis, double value) {
  const bool a_first = std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  const Vec3& p = a_first ? a : b;
  const Vec3& q = a_first ? b : a;
  return p + (value - p[axis]) / (q[axis] - p[axis]) * (q - p);
}

// Sutherland-Hodgman against one axis-aligned half-space (below: x[axis] <= value).
std::vector<Vec3> clip(const std::vector<Vec3>& in, int axis, double value, bool below) {
  std::vector<Vec3> out;
  auto inside = [&](const Vec3& p) { return below ? p[axis] <= value : p[axis] >= value; };
  for (size_t i = 0; i < in.size(); ++i) {
    const Vec3& a = in[i];
    const Vec3& b = in[(i + 1) % in.size()];
    if (inside(a)) out.push_back(a);
    if (inside(a) != inside(b)) out.push_back(crossing(a, b, axis, value));
  }
  return out;
}

// Generalised winding number (sum of the triangles' solid angles / 4 pi) > 1/2: inside.
bool insideSolid(const TriMesh& mesh, const Vec3& p) {
  double omega = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - p, b = mesh.vertices[t[1]] - p, c = mesh.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    omega += 2 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return std::abs(omega) > 2 * kPi;
}

// The piece's points (polygon corners, corners of the cell inside the solid, without exact
// duplicates) and its concavity.
void describePiece(const Solid& solid, Cell& cell) {
  std::vector<Vec3>& points = cell.piece.points;
  points.clear();
  for (const Polygon& p : cell.polygons) points.insert(points.end(), p.corners.begin(), p.corners.end());
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner = cell.box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    if (insideSolid(solid.mesh, corner)) points.push_back(corner);
  }
  auto less = [](const Vec3& a, const Vec3& b) { return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3); };
  std::sort(points.begin(), points.end(), less);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  double concavity = 0;
  for (const Polygon& p : cell.polygons) {
    const Vec3& n = solid.normal[p.triangle];
    const double offset = n.dot(solid.mesh.vertices[solid.mesh.triangles[p.triangle][0]]);
    for (const Vec3& q : points) concavity = std::max(concavity, n.dot(q) - offset);
  }
  cell.piece.concavity = concavity;
}

Eigen::AlignedBox3d boundsOf(const std::vector<Vec3>& points) {
  Eigen::AlignedBox3d box;
  for (const Vec3& p : points) box.extend(p);
  return box;
}

// The part of `parent` on one side of x[axis] = value.
Cell half(const Solid& solid, const Cell& parent, int axis, double value, bool below) {
  Cell cell;
  cell.box = parent.box;
  (below ? cell.box.max() : cell.box.min())[axis] = value;
  for (const Polygon& p : parent.polygons) {
    std::vector<Vec3> corners = clip(p.corners, axis, value, below);
    if (corners.size() < 3) continue;
    // A face lying in the cut plane bounds the solid on one side only: the side it faces away from.
    const bool in_plane = std::all_of(corners.begin(), corners.end(), [&](const Vec3& c) { return c[axis] == value; });
    if (in_plane && !(below ? solid.normal[p.triangle][axis] > 0 : solid.normal[p.triangle][axis] < 0)) continue;
    cell.polygons.push_back({std::move(corners), p.triangle});
  }
  describePiece(solid, cell);
  return cell;
}

// A piece worth keeping: solid of some thickness along every axis.
bool substantial(const Cell& cell, double min_extent) {
  return !cell.piece.points.empty() && boundsOf(cell.piece.points).sizes().minCoeff() >= min_extent;
}

// The two halves of `cell` at the midplane of its points' bounds along the axis whose worse half
// is least concave (ties: the longer axis); empty when no split leaves two substantial halves.
std::vector<Cell> split(const Solid& solid, const Cell& cell, double min_extent) {
  const Eigen::AlignedBox3d bounds = boundsOf(cell.piece.points);
  int axes[3] = {0, 1, 2};
  std::stable_sort(axes, axes + 3, [&](int a, int b) { return bounds.sizes()[a] > bounds.sizes()[b]; });
  std::vector<Cell> best;
  double best_concavity = 0;
  for (int axis : axes) {
    const double middle = bounds.center()[axis];
    std::vector<Cell> halves{half(solid, cell, axis, middle, true), half(solid, cell, axis, middle, false)};
    if (!substantial(halves[0], min_extent) || !substantial(halves[1], min_extent)) continue;
    const double worst = std::max(halves[0].piece.concavity, halves[1].piece.concavity);
    if (best.empty() || worst < best_concavity) best = std::move(halves), best_concavity = worst;
  }
  return best;
}

// The volume of the points' convex hull (Qhull); 0 when there is no 3D hull. Qhull's messages go
// to a memory stream that is thrown away.
double hullVolume(const std::vector<Vec3>& points) {
  if (points.size() < 4) return 0;
  std::vector<coordT> coords;
  for (const Vec3& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  char* text = nullptr;
  size_t text_size = 0;
  FILE* messages = open_memstream(&text, &text_size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, messages);
  char options[] = "qhull Qt";
  double volume = 0;
  if (qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr, messages) == 0) {
    qh_getarea(qh, qh->facet_list);
    volume = qh->totvol;
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(messages);
  std::free(text);
  return volume;
}

Solid solidOf(const TriMesh& mesh) {
  Solid solid{mesh, {}};
  const double orientation = solidProperties(mesh).volume < 0 ? -1.0 : 1.0;  // inside-out meshes point in
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3 n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
    solid.normal.push_back(n.norm() > 0 ? Vec3(orientation * n.normalized()) : Vec3::Zero());
  }
  return solid;
}

Cell wholeSolid(const Solid& solid) {
  Cell cell;
  cell.box = solid.mesh.bounds();
  for (size_t t = 0; t < solid.mesh.triangles.size(); ++t) {
    const auto& tri = solid.mesh.triangles[t];
    cell.polygons.push_back({{solid.mesh.vertices[tri[0]], solid.mesh.vertices[tri[1]], solid.mesh.vertices[tri[2]]},
                             static_cast<int>(t)});
  }
  describePiece(solid, cell);
  return cell;
}

}  // namespace

std::vector<ConvexPiece> convexDecomposition(const TriMesh& mesh, const ConvexDecompositionLimits& limits) {
  if (mesh.triangles.empty() || !analyzeTopology(mesh).closed()) return {ConvexPiece{mesh.vertices, 0}};
  const double solid_volume = std::abs(solidProperties(mesh).volume);
  if (hullVolume(mesh.vertices) <= (1 + limits.hull_excess) * solid_volume) return {ConvexPiece{mesh.vertices, 0}};
  const Solid solid = solidOf(mesh);
  std::vector<Cell> cells{wholeSolid(solid)};
  std::vector<char> final(1, 0);  // a cell no split improves
  while (static_cast<int>(cells.size()) < limits.max_pieces) {
    int worst = -1;
    for (size_t i = 0; i < cells.size(); ++i)
      if (!final[i] && cells[i].piece.concavity > limits.concavity && (worst < 0 || cells[i].piece.concavity > cells[worst].piece.concavity))
        worst = static_cast<int>(i);
    if (worst < 0) break;
    std::vector<Cell> halves = split(solid, cells[worst], limits.min_extent);
    if (halves.empty()) {
      final[worst] = 1;
      continue;
    }
    cells[worst] = std::move(halves[0]);
    cells.insert(cells.begin() + worst + 1, std::move(halves[1]));
    final.insert(final.begin() + worst + 1, 0);
  }
  if (cells.size() == 1) return {ConvexPiece{mesh.vertices, cells[0].piece.concavity}};
  std::vector<ConvexPiece> pieces;
  for (Cell& c : cells) pieces.push_back(std::move(c.piece));
  return pieces;
}

}  // namespace graspsim
