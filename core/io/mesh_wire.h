// The binary form in which the mesh import helper (graspsim_mesh_import, core/io/mesh_importer/)
// hands a mesh back to graspsim through a pipe: a fixed header, then either the mesh or an error
// message. Both ends run on the same machine from the same build, so numbers are in native byte
// order and layout; the magic catches a helper from another build or a garbled stream.
// A mesh is sent as: header, repair report, surface vertices and triangles, then the vertices and
// triangles of the mass solid (none when the surface itself is closed and gives the mass).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/mesh_repair_report.h"

namespace graspsim::mesh_wire {

constexpr uint64_t kMagic = 0x32304853454d5347ull;  // "GSMESH02" read as little-endian bytes

enum class Status : uint32_t { Mesh = 0, Error = 1 };

struct Header {
  uint64_t magic = kMagic;
  uint32_t status = 0;         // a Status
  uint32_t message_bytes = 0;  // Error: the length of the UTF-8 message that follows
  uint64_t vertices = 0;       // Mesh: this many vertices follow, 3 doubles each [file units]
  uint64_t triangles = 0;      // Mesh: then this many triangles, 3 int32 vertex indices each
  uint64_t mass_vertices = 0;  // Mesh: then the mass solid's vertices (0: the surface is the solid)
  uint64_t mass_triangles = 0; // Mesh: and its triangles
};

// A mesh as the helper sends it: flat arrays, node transforms already applied.
struct FlatMesh {
  std::vector<double> xyz;         // 3 per vertex
  std::vector<int32_t> triangles;  // 3 per triangle
};

// What the helper hands back: the repaired surface (for collision and drawing), the closed solid
// whose mass properties the body gets when the surface is not closed (its closed parts and the
// convex hull of its open parts; empty when the surface is closed), and what the repair did.
struct Imported {
  FlatMesh surface;
  FlatMesh mass_solid;
  MeshRepairReport repair;
};

// Writers for the helper; false when the pipe is gone (graspsim stopped waiting).
bool writeMesh(int fd, const Imported& mesh);
bool writeError(int fd, const std::string& message);

}  // namespace graspsim::mesh_wire
