// Mesh import through its isolation (core/io/mesh_import): the first byte picks the format, the
// rest is the file, imported by the helper process under small limits. Whatever the helper does
// (assimp failing, crashing, running out of memory), graspsim must end with InputError. One
// process start per input: slow (tens of ms), so fuzz_mesh_checks covers the in-process checks.
#include <cstdint>
#include <string>

#include "core/common/error.h"
#include "core/io/mesh_import.h"
#include "tests/fuzz/fuzz_input.h"

namespace {
const char* const kExtensions[] = {".stl", ".obj", ".ply", ".off", ".dae"};
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto in = graspsim::fuzz::splitChoice(data, size, std::size(kExtensions));
  const std::string path = graspsim::fuzz::writeInputFile(in.data, in.size, kExtensions[in.choice]);
  graspsim::MeshImportLimits limits;
  limits.max_triangles = 100'000;
  limits.max_vertices = 300'000;
  limits.max_memory_mib = 1024;
  limits.max_cpu_seconds = 5;
  limits.timeout_seconds = 10;
  try {
    const graspsim::TriMesh mesh = graspsim::importMesh(path, graspsim::SourceLoc{"fuzz", 1}, limits);
    // importMesh's promise: indices in range (it refuses the mesh otherwise).
    for (const auto& t : mesh.triangles)
      for (int k : t)
        if (k < 0 || k >= static_cast<int>(mesh.vertices.size())) __builtin_trap();
  } catch (const graspsim::InputError&) {
  }
  return 0;
}
