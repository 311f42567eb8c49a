// The mesh import helper's checks before assimp runs (core/io/mesh_importer/declared_sizes,
// collada_cycles), in-process and fast: the first byte picks the format, the rest is the file.
// They must answer (a problem or "") for any bytes.
#include <cstdint>
#include <string>

#include "core/io/mesh_importer/collada_cycles.h"
#include "core/io/mesh_importer/declared_sizes.h"
#include "tests/fuzz/fuzz_input.h"

namespace {
const char* const kExtensions[] = {".stl", ".obj", ".ply", ".off", ".dae"};
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto in = graspsim::fuzz::splitChoice(data, size, std::size(kExtensions));
  const std::string ext = kExtensions[in.choice];
  const std::string path = graspsim::fuzz::writeInputFile(in.data, in.size, ext);
  graspsim::mesh_importer::checkDeclaredSizes(path, ext, {100'000, 300'000});
  if (ext == ".dae") graspsim::mesh_importer::findInstanceCycle(path);
  return 0;
}
