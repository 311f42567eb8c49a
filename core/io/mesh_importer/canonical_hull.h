// The convex hull of a point set as a closed triangle mesh that is a function of the set alone.
//
// CGAL's convex_hull_3 triangulates a facet with more than three corners (a flat bottom, a cut
// face) in an order that follows where its internal data happen to lie in memory: the same points
// gave different triangles with another malloc layout (another machine, GLIBC_TUNABLES), so the
// mass properties summed over them differed in their last bits, and with them everything keyed on
// or simulated from those bits. Here the hull's triangles are merged back into its planar facets
// (coplanarity decided exactly) and each facet is fanned from its lexicographically smallest
// corner; vertices and triangles are written in sorted order.
#pragma once

#include <vector>

#include "core/io/mesh_importer/cgal_mesh.h"
#include "core/io/mesh_wire.h"

namespace graspsim::mesh_importer {

// Appends the hull of `points` to `out` (nothing when the points span no volume).
void appendCanonicalHull(std::vector<Point> points, mesh_wire::FlatMesh& out);

}  // namespace graspsim::mesh_importer
