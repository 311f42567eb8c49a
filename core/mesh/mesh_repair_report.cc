#include "core/mesh/mesh_repair_report.h"

#include <sstream>
#include <vector>

namespace graspsim {

namespace {

// "3 duplicate vertices merged" etc. for the non-zero counts.
void addCount(std::vector<std::string>& parts, uint64_t n, const char* what) {
  if (n > 0) parts.push_back(std::to_string(n) + " " + what);
}

}  // namespace

std::string describeRepair(const MeshRepairReport& r) {
  std::vector<std::string> parts;
  addCount(parts, r.merged_vertices, "duplicate vertices merged");
  addCount(parts, r.removed_triangles, "degenerate or duplicate triangles removed");
  addCount(parts, r.stitched_edges, "border edges stitched");
  addCount(parts, r.split_vertices, "non-manifold vertices split");
  addCount(parts, r.holes_filled, "holes filled");
  addCount(parts, r.holes_left, "holes left open");
  // Merging alone is what every STL needs (corners stored per triangle): not worth a line.
  const bool merged_only = parts.size() == (r.merged_vertices > 0 ? 1u : 0u);
  if (merged_only && r.boundary_edges_after == 0 && r.self_intersecting == 0) return {};
  std::ostringstream out;
  out << "as read " << r.boundary_edges_before << " boundary, " << r.nonmanifold_edges_before
      << " non-manifold edges; after repair " << r.boundary_edges_after << " boundary edges";
  for (size_t i = 0; i < parts.size(); ++i) out << (i == 0 ? ": " : ", ") << parts[i];
  if (r.parts > 1) out << "; " << r.parts << " parts, " << r.open_parts << " open";
  if (r.self_intersecting) out << "; its parts intersect: a common volume counts once per part";
  return out.str();
}

std::string inertiaNote(const MeshRepairReport& r) {
  if (!r.mass_from_hull) return {};
  std::ostringstream out;
  out << "inertia from the convex hull: " << r.boundary_edges_after << " boundary edges";
  if (r.parts > 1) out << " in " << r.open_parts << " of " << r.parts << " parts (closed parts exact)";
  return out.str();
}

}  // namespace graspsim
