// Mesh files, guarded: the extension is checked against an allowlist and the file's size against
// a cap before anything reads it; the import itself (assimp) runs in a helper process of its own,
// graspsim_mesh_import (core/io/mesh_importer/), under memory, CPU and wall-clock limits, so that
// a hostile or broken file can make the import fail but never crash, exhaust or hang graspsim.
// The helper refuses, before importing, files whose headers declare more data than they hold or
// more than the caps, and Collada node cycles, then repairs the mesh with CGAL
// (mesh_importer/mesh_repair.h: merge, stitch, orient, split non-manifold vertices, fill small
// holes) and, when it is still not closed, adds the solid its mass properties come from (its
// closed parts and the convex hull of the open ones). graspsim checks the result (finite
// vertices, valid indices, not empty).
#pragma once

#include <memory>
#include <string>

#include "core/common/error.h"
#include "core/mesh/imported_mesh.h"

namespace graspsim {

// Formats we accept: ".stl", ".obj", ".ply", ".off", ".dae", ".gltf", ".glb", ".3mf" (case-insensitive).
bool isAllowedMeshExtension(const std::string& path);
std::string allowedMeshExtensions();  // for messages

struct MeshImportLimits {
  size_t max_file_bytes = 256u << 20;
  size_t max_triangles = 4'000'000;
  size_t max_vertices = 12'000'000;  // three per triangle, as per-face formats (STL) have them
  size_t max_memory_mib = 4096;      // [MiB] address space of the import process
  int max_cpu_seconds = 120;         // [s] CPU time of the import process
  double timeout_seconds = 180;      // [s] wall-clock time of the import, process start included
};

// Loads all meshes of the file, node transforms applied, merged into one mesh and repaired
// (vertices at identical positions welded, so closed meshes from per-face formats such as STL stay
// closed). Throws InputError naming `where` (the referencing XML line) and the file on any problem
// of the file, in one message; std::runtime_error when the helper program cannot be found or started.
ImportedMesh importRepairedMesh(const std::string& path, const SourceLoc& where, const MeshImportLimits& limits = {});

// The repaired surface alone (for drawing, where no mass is needed).
TriMesh importMesh(const std::string& path, const SourceLoc& where, const MeshImportLimits& limits = {});

// Where importMesh finds graspsim_mesh_import: next to the running program, else where the build
// put it.
std::string meshImporterPath();

}  // namespace graspsim
