// graspsim_mesh_import FILE MAX_MEMORY_MIB MAX_CPU_SECONDS MAX_TRIANGLES MAX_VERTICES
//
// Reads one mesh file with assimp, repairs it (mesh_repair.h) and writes it to stdout in the form of core/io/mesh_wire.h:
// the mesh, or a message saying why it cannot be had. graspsim runs this as a process of its own
// (core/io/mesh_import.cc) so that assimp crashing, exhausting memory or looping on a hostile file
// cannot take graspsim down; the limits are set here, on this process, before the file is opened.
// Exit status: 0 when a mesh or a message was written, 3 when memory ran out even for the message,
// 2 for a wrong command line.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

#include "core/common/sanitized_build.h"
#include "core/io/mesh_importer/assimp_reader.h"
#include "core/io/mesh_importer/collada_cycles.h"
#include "core/io/mesh_importer/declared_sizes.h"
#include "core/io/mesh_importer/mesh_repair.h"
#include "core/io/mesh_wire.h"

#ifdef GRASPSIM_ADDRESS_SANITIZED
// This process is the boundary that contains a crash inside assimp (a Collada file nested
// 100000 deep overflows its stack): the parent reports "mesh import crashed (SIGSEGV)". ASan
// would catch that signal and exit 1 with a "stack-overflow" report instead, so in an ASan build
// the helper leaves SIGSEGV and SIGBUS to the kernel, as in a release build. ASan still reports
// every memory error it detects by instrumentation (those are not signals).
extern "C" const char* __asan_default_options() { return "handle_segv=0:handle_sigbus=0"; }
#endif

namespace {

using namespace graspsim;

constexpr int kOutOfMemory = 3;
constexpr int kUsage = 2;
constexpr rlim_t kStackBytes = 8u << 20;

// ASan and TSan reserve terabytes of address space for their shadow memory at start, so an
// address-space limit would make every later allocation fail; in a sanitized build
// (GRASPSIM_SANITIZE, GRASPSIM_FUZZ) the import runs without it (CPU, stack and wall-clock
// limits still hold): kSanitizedBuild (core/common/sanitized_build.h).

struct Args {
  std::string file;
  uint64_t max_memory_mib = 0, max_cpu_seconds = 0, max_triangles = 0, max_vertices = 0;
};

bool parseCount(const char* text, uint64_t& out) {
  char* end = nullptr;
  out = std::strtoull(text, &end, 10);
  return end != text && *end == '\0' && out > 0;
}

// Address space (so allocation fails cleanly instead of the machine swapping), CPU time (SIGXCPU
// ends a loop), a stack of the usual 8 MiB whatever graspsim runs with (so runaway recursion in
// assimp ends the same way everywhere), and no core files from a crash.
void limitThisProcess(const Args& a) {
  const rlim_t bytes = static_cast<rlim_t>(a.max_memory_mib) << 20;
  const rlimit memory{bytes, bytes};
  const rlimit cpu{static_cast<rlim_t>(a.max_cpu_seconds), static_cast<rlim_t>(a.max_cpu_seconds + 1)};
  const rlimit stack{kStackBytes, kStackBytes};
  const rlimit core{0, 0};
  if (!kSanitizedBuild) setrlimit(RLIMIT_AS, &memory);
  setrlimit(RLIMIT_CPU, &cpu);
  setrlimit(RLIMIT_STACK, &stack);
  setrlimit(RLIMIT_CORE, &core);
}

std::string lowerExtension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// The checks that need no import, then the import.
mesh_wire::FlatMesh readMesh(const Args& a) {
  const std::string ext = lowerExtension(a.file);
  const std::string declared =
      mesh_importer::checkDeclaredSizes(a.file, ext, mesh_importer::SizeCaps{a.max_triangles, a.max_vertices});
  if (!declared.empty()) throw std::runtime_error(declared);
  if (ext == ".dae") {
    const std::string node = mesh_importer::findInstanceCycle(a.file);
    if (!node.empty())
      throw std::runtime_error("Collada node '" + node + "' instances itself, directly or through other nodes");
  }
  return mesh_importer::readWithAssimp(a.file, a.max_triangles, a.max_vertices);
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (argc != 6 || !parseCount(argv[2], a.max_memory_mib) || !parseCount(argv[3], a.max_cpu_seconds) ||
      !parseCount(argv[4], a.max_triangles) || !parseCount(argv[5], a.max_vertices)) {
    static const char usage[] = "usage: graspsim_mesh_import FILE MAX_MEMORY_MIB MAX_CPU_SECONDS MAX_TRIANGLES MAX_VERTICES\n";
    (void)!write(2, usage, sizeof usage - 1);
    return kUsage;
  }
  a.file = argv[1];
  limitThisProcess(a);
  try {
    const mesh_wire::Imported mesh = mesh_importer::repairMesh(readMesh(a));
    return mesh_wire::writeMesh(1, mesh) ? 0 : 1;
  } catch (const std::bad_alloc&) {
  } catch (const std::exception& e) {
    return mesh_wire::writeError(1, e.what()) ? 0 : 1;
  }
  // Out of memory: the import's allocations are released by now, so the message usually fits.
  try {
    return mesh_wire::writeError(1, "ran out of memory (limit " + std::to_string(a.max_memory_mib) + " MiB)") ? 0 : 1;
  } catch (const std::bad_alloc&) {
    return kOutOfMemory;
  }
}
