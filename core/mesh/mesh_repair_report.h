// What the mesh import helper found in a mesh file and did to it (core/io/mesh_importer/
// mesh_repair.cc): counts of defects before and after the repair, and where the mass properties
// come from. Plain fixed-width data, as it crosses the helper's pipe (core/io/mesh_wire.h).
#pragma once

#include <cstdint>
#include <string>

namespace graspsim {

struct MeshRepairReport {
  uint64_t input_vertices = 0, input_triangles = 0;  // as the file gave them
  // Topology as read, vertices at identical positions merged (what graspsim reported before it repaired).
  uint64_t boundary_edges_before = 0, nonmanifold_edges_before = 0, misoriented_edges_before = 0;
  uint64_t merged_vertices = 0;     // duplicate (or unused) vertices merged away
  uint64_t removed_triangles = 0;   // degenerate or duplicate triangles removed
  uint64_t stitched_edges = 0;      // border edge pairs stitched together
  uint64_t split_vertices = 0;      // vertices duplicated to make the surface manifold and orientable
  uint64_t holes_filled = 0, holes_left = 0;
  uint64_t boundary_edges_after = 0;
  uint64_t parts = 0, open_parts = 0;  // connected components after the repair, and those not closed
  uint32_t self_intersecting = 0;   // 1: several closed parts intersect (checked only for closed meshes of several parts)
  uint32_t mass_from_hull = 0;      // 1: the open parts' mass properties are their convex hull's
  double seconds = 0;               // [s] the repair's wall-clock time in the helper

};

// One line for users: the defects as read and after the repair, and what the repair did; "" for a
// clean mesh (one that needed no more than merging vertices stored per triangle).
std::string describeRepair(const MeshRepairReport& r);

// "inertia from the convex hull: N boundary edges ..." when the hull gives the mass; "" otherwise.
std::string inertiaNote(const MeshRepairReport& r);

}  // namespace graspsim
