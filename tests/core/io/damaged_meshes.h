// Generated meshes with known mass properties, the damage real files carry (holes, flipped
// faces, per-face vertices, degenerate triangles, non-manifold edges, several parts), and writers
// of the file formats graspsim imports, for the mesh intake tests.
#pragma once

#include <string>

#include "core/mesh/tri_mesh.h"

namespace graspsim::test {

// A box of edge lengths `size` centred on `centre`, each face an n x n grid of squares (two
// triangles each, counter-clockwise from outside); vertices on shared edges are duplicated per
// face at bit-identical positions, as per-face formats write them.
TriMesh gridBox(const Vec3& size, int n, const Vec3& centre = Vec3::Zero());

// A closed n-gon prism (radius to the corners, along z from 0 to height), caps fanned.
TriMesh prism(double radius, double height, int n, bool caps = true);

// Damage.
void removeTriangles(TriMesh& m, const std::vector<int>& which);
void flipTriangles(TriMesh& m, int every);   // every k-th triangle reversed
TriMesh perFaceVertices(const TriMesh& m);   // three fresh vertices per triangle (STL-like)

// Mass properties of a solid box: volume, and the inertia per unit density about its centre.
struct BoxSolid {
  double volume;
  Mat3 inertia_unit;
};
BoxSolid boxSolid(const Vec3& size);

// File texts of `m` in each format.
std::string offText(const TriMesh& m);
std::string objText(const TriMesh& m);
std::string plyAsciiText(const TriMesh& m);
std::string stlAsciiText(const TriMesh& m);
std::string stlBinaryBytes(const TriMesh& m);
std::string colladaText(const TriMesh& m);
std::string gltfText(const TriMesh& m);   // one .gltf with its buffer embedded as a data URI
std::string glbBytes(const TriMesh& m);
std::string threeMfBytes(const TriMesh& m);  // a zip (stored) holding 3D/3dmodel.model

}  // namespace graspsim::test
