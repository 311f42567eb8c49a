// Convex pieces of a concave solid, for engines that collide every mesh as its convex hull
// (MuJoCo 2.2): a mug's handle as a row of pieces keeps its hole, its body as wall segments and a
// floor keeps its cavity. No engine types here; the MuJoCo layout (core/physics/mjcf_layout.h) uses it.
//
// Only a solid whose convex hull is more than `hull_excess` larger than itself is cut (Qhull
// measures the hull): a mug, a cup, a handle, a banana; not a can whose hull only closes a shallow
// recess in its lid. Method: axis-aligned bisection of the solid's bounding box, best first. A piece is the solid
// inside one box cell, given by its points: the vertices of the surface triangles clipped to the
// cell (Sutherland-Hodgman) and the cell's corners inside the solid (winding number), so the hull
// of the points is exactly the hull of (solid ∩ cell) and the pieces' hulls cover the solid with
// no gap. A piece's concavity is how far any of its points lies in front of the plane of one of
// its own surface triangles (0 for a convex piece; about the depth a hull fills in). The most
// concave piece is split at the midplane of its points' bounding box along the axis that leaves
// the smaller worst concavity, until every piece is within the tolerance or the piece budget is
// spent. Deterministic: plain double arithmetic in a fixed order.
#pragma once

#include <vector>

#include "core/mesh/tri_mesh.h"

namespace graspsim {

struct ConvexDecompositionLimits {
  double hull_excess = 0.1;   // a solid whose hull's volume is at most (1 + this) times its own stays one piece
  double concavity = 0.001;   // [m] a piece whose points lie at most this far in front of its surface counts as convex
  int max_pieces = 32;        // pieces at most (the most concave are split first)
  double min_extent = 1e-4;   // [m] a piece thinner than this along an axis (a sliver on a cell face) is dropped
};

struct ConvexPiece {
  std::vector<Vec3> points;  // in the mesh frame; their convex hull is the piece
  double concavity = 0;      // [m] as above
};

// The pieces of the solid a closed mesh bounds. One piece holding the mesh's vertices when the
// hull adds little (hull_excess), the mesh is convex within the tolerance, or open (an open surface
// bounds no solid to cut).
std::vector<ConvexPiece> convexDecomposition(const TriMesh& mesh, const ConvexDecompositionLimits& limits = {});

}  // namespace graspsim
