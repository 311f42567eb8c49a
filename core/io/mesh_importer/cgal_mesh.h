// The CGAL types the import helper's repair and hull share: exact predicates (orientation and
// coplanarity are decided exactly on the file's doubles), inexact constructions.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace graspsim::mesh_importer {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Face = Mesh::Face_index;
using Halfedge = Mesh::Halfedge_index;

}  // namespace graspsim::mesh_importer
