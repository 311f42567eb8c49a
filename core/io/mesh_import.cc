#include "core/io/mesh_import.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <tuple>
#include <vector>

#include "core/io/child_process.h"
#include "core/io/mesh_cache.h"
#include "core/io/mesh_wire.h"

namespace graspsim {

namespace fs = std::filesystem;

namespace {
const std::array<const char*, 8> kAllowed = {".stl", ".obj", ".ply", ".off", ".dae", ".gltf", ".glb", ".3mf"};
// Formats whose geometry is all in the file itself, so that the file's bytes decide the import
// (glTF and Collada may pull buffers or nodes from other files): only these go to the disk cache.
const std::array<const char*, 4> kSelfContained = {".stl", ".obj", ".ply", ".off"};
constexpr uint32_t kMaxMessageBytes = 64u << 10;
// The helper's exit status when memory ran out even for its message (mesh_importer/main.cc).
constexpr int kHelperOutOfMemory = 3;

// The wire's arrays land directly in TriMesh's.
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(std::array<int, 3>) == 3 * sizeof(int32_t), "a triangle must be three packed int32");

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string seconds(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

// What the helper wrote: a mesh, or the problem it reported. `complete` is false when its output
// ended early (it then died; its exit says how).
struct Received {
  ImportedMesh mesh;
  std::string problem;
  bool complete = false;
};

// Where the wire bytes come from: the helper's pipe, or a disk cache entry. Reads exactly n bytes;
// false when they are not there.
using ReadWire = std::function<bool(void*, size_t)>;

bool readMesh(const ReadWire& read, uint64_t vertices, uint64_t triangles, TriMesh& mesh) {
  mesh.vertices.resize(vertices);
  mesh.triangles.resize(triangles);
  return read(mesh.vertices.data(), vertices * sizeof(Vec3)) && read(mesh.triangles.data(), triangles * sizeof(mesh.triangles[0]));
}

Received receive(const ReadWire& read, const MeshImportLimits& limits) {
  Received r;
  mesh_wire::Header h;
  if (!read(&h, sizeof h)) return r;
  r.complete = true;
  if (h.magic != mesh_wire::kMagic) {
    r.problem = "the mesh import helper sent something unreadable (a graspsim_mesh_import from another build?)";
  } else if (h.status == static_cast<uint32_t>(mesh_wire::Status::Error)) {
    r.problem.resize(std::min(h.message_bytes, kMaxMessageBytes));
    r.complete = read(r.problem.data(), r.problem.size());
  } else if (h.vertices > limits.max_vertices || h.triangles > limits.max_triangles) {
    r.problem = "has " + std::to_string(h.triangles) + " triangles and " + std::to_string(h.vertices) +
                " vertices, more than the limits " + std::to_string(limits.max_triangles) + " and " +
                std::to_string(limits.max_vertices);
  } else if (h.mass_vertices > limits.max_vertices || h.mass_triangles > limits.max_triangles) {
    r.problem = "the import helper sent a mass solid larger than the limits";
  } else {
    r.complete = read(&r.mesh.repair, sizeof r.mesh.repair) && readMesh(read, h.vertices, h.triangles, r.mesh.surface);
    if (r.complete && h.mass_triangles > 0)
      r.complete = readMesh(read, h.mass_vertices, h.mass_triangles, r.mesh.mass_solid.emplace());
  }
  return r;
}

// How the helper ended, when that is the problem; "" for a normal exit.
std::string exitProblem(const ChildExit& e, const std::string& stderr_text, const MeshImportLimits& limits) {
  std::string detail = stderr_text.substr(0, stderr_text.find('\n'));
  if (!detail.empty()) detail = ": " + detail;
  switch (e.how) {
    case ChildExit::How::TimedOut:
      return "mesh import took longer than " + seconds(limits.timeout_seconds) + " (stopped)";
    case ChildExit::How::Signaled:
      // graspsim stopped reading on purpose (the result was complete, or already refused).
      if (e.code == SIGPIPE) return {};
      if (e.code == SIGXCPU) return "mesh import used more than " + seconds(limits.max_cpu_seconds) + " of CPU time (stopped)";
      return "mesh import crashed (" + signalName(e.code) + ")" + detail;
    case ChildExit::How::Exited:
      if (e.code == kHelperOutOfMemory)
        return "mesh import ran out of memory (limit " + std::to_string(limits.max_memory_mib) + " MiB)";
      if (e.code != 0) return "mesh import failed (exit status " + std::to_string(e.code) + ")" + detail;
  }
  return {};
}

// The mesh as the helper process reads it; throws InputError through `fail`. With `wire`, the
// bytes the helper sent are kept there too (for the disk cache; emptied when over its bound).
template <class Fail>
ImportedMesh importInHelper(const std::string& path, const MeshImportLimits& limits, Fail fail, std::string* wire) {
  ChildProcess child(meshImporterPath(),
                     {path, std::to_string(limits.max_memory_mib), std::to_string(limits.max_cpu_seconds),
                      std::to_string(limits.max_triangles), std::to_string(limits.max_vertices)},
                     limits.timeout_seconds, {kHugePageMallocEnvironment});
  bool keep = wire != nullptr;
  Received r = receive(
      [&](void* data, size_t n) {
        if (!child.read(data, n)) return false;
        keep = keep && wire->size() + n <= kMeshCacheMaxWireBytes;
        if (keep) wire->append(static_cast<const char*>(data), n);
        return true;
      },
      limits);
  if (wire && !keep) wire->clear();
  const ChildExit end = child.wait();
  if (auto problem = exitProblem(end, child.errorOutput(), limits); !problem.empty()) fail(problem);
  if (!r.complete) fail("mesh import ended without a result");
  if (!r.problem.empty()) fail(r.problem);
  return std::move(r.mesh);
}

// The limits as one string, every field at full precision: imports under other limits are other
// imports (a file within one memory limit may not be within a smaller one), for the memo and the
// disk cache alike.
std::string limitsKey(const MeshImportLimits& l) {
  char timeout[32];
  std::snprintf(timeout, sizeof timeout, "%.17g", l.timeout_seconds);
  return std::to_string(l.max_file_bytes) + " " + std::to_string(l.max_triangles) + " " + std::to_string(l.max_vertices) +
         " " + std::to_string(l.max_memory_mib) + " " + std::to_string(l.max_cpu_seconds) + " " + timeout;
}

// Imports already made by this process. One process often imports the same file more than once
// (a campaign worker sizes up its trial's object, then builds the trial's scene with it; a scene
// may use one mesh for several bodies), and each import is a helper process, assimp and CGAL.
// An entry holds the file's bytes and is used only when the file still has exactly those bytes
// and the limits are the same, so it can never answer for another file or a changed one. Small
// files only, and a bounded total.
class ImportMemo {
 public:
  static constexpr std::uintmax_t kMaxFileBytes = kMeshCacheMaxSourceBytes;
  static constexpr size_t kMaxTotalBytes = 64u << 20;

  std::optional<ImportedMesh> find(const std::string& path, const std::string& bytes, const MeshImportLimits& limits) {
    const std::string key = limitsKey(limits);
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const Entry& e : entries_)
      if (e.path == path && e.limits == key && e.bytes == bytes) return e.mesh;
    return std::nullopt;
  }

  void remember(const std::string& path, std::string bytes, const MeshImportLimits& limits, const ImportedMesh& mesh) {
    const std::lock_guard<std::mutex> lock(mutex_);
    total_ += bytes.size() + meshBytes(mesh);
    entries_.push_back({path, std::move(bytes), limitsKey(limits), mesh});
    while (total_ > kMaxTotalBytes && !entries_.empty()) {  // the oldest go first
      total_ -= entries_.front().bytes.size() + meshBytes(entries_.front().mesh);
      entries_.erase(entries_.begin());
    }
  }

 private:
  struct Entry {
    std::string path, bytes;
    std::string limits;  // limitsKey
    ImportedMesh mesh;
  };
  static size_t meshBytes(const ImportedMesh& m) {
    auto of = [](const TriMesh& t) { return t.vertices.size() * sizeof(Vec3) + t.triangles.size() * sizeof(t.triangles[0]); };
    return of(m.surface) + (m.mass_solid ? of(*m.mass_solid) : 0);
  }
  std::mutex mutex_;
  std::vector<Entry> entries_;
  size_t total_ = 0;
};

ImportMemo& importMemo() {
  static ImportMemo memo;
  return memo;
}

// What is wrong with an imported mesh (its surface, or the solid its mass comes from), or "".
std::string importedMeshDefect(const ImportedMesh& mesh) {
  if (std::string defect = findMeshDefect(mesh.surface); !defect.empty()) return defect;
  if (mesh.mass_solid)
    if (std::string defect = findMeshDefect(*mesh.mass_solid); !defect.empty()) return "its mass solid: " + defect;
  return "";
}

// What decides an import besides the file's bytes, for the disk cache (core/io/mesh_cache.h): the
// helper build (its size and content hash: a rebuilt helper is another importer, a copied one the
// same), the wire format, the file's format and the limits. "" when the file must not be cached on
// disk (a format that can read other files, or a helper that cannot be read).
std::string diskCacheIdentity(const std::string& path, const MeshImportLimits& limits) {
  const std::string ext = lowerExtension(path);
  if (std::find_if(kSelfContained.begin(), kSelfContained.end(), [&](const char* e) { return ext == e; }) == kSelfContained.end())
    return "";
  static const std::string helper = programFingerprint(meshImporterPath());
  if (helper.empty()) return "";
  return "graspsim mesh import\nhelper " + helper + "\nwire " + std::to_string(mesh_wire::kMagic) + "\nformat " + ext +
         "\nlimits " + limitsKey(limits) + "\n";
}

// The byte count a mesh reply with this header holds, header included; 0 for any other reply.
uint64_t meshReplyBytes(const mesh_wire::Header& h) {
  if (h.magic != mesh_wire::kMagic || h.status != static_cast<uint32_t>(mesh_wire::Status::Mesh)) return 0;
  const uint64_t vertex = sizeof(Vec3), triangle = 3 * sizeof(int32_t);
  return sizeof h + sizeof(MeshRepairReport) + h.vertices * vertex + h.triangles * triangle + h.mass_vertices * vertex +
         h.mass_triangles * triangle;
}

// The mesh a disk cache entry holds, read and checked as the helper's output is; an entry that
// does not read back whole, or holds a defective mesh, is removed and counts as a miss.
std::optional<ImportedMesh> cachedMesh(const std::string& identity, const std::string& source, const MeshImportLimits& limits) {
  const std::optional<std::string> wire = processMeshCache().find(identity, source);
  if (!wire) return std::nullopt;
  // The counts its header declares must add up to its size before anything is allocated for them
  // (the counts are below the limits, which still allow hundreds of MB).
  mesh_wire::Header h;
  if (wire->size() < sizeof h) return processMeshCache().drop(identity, source), std::nullopt;
  std::memcpy(&h, wire->data(), sizeof h);
  if (h.vertices > limits.max_vertices || h.triangles > limits.max_triangles || h.mass_vertices > limits.max_vertices ||
      h.mass_triangles > limits.max_triangles || meshReplyBytes(h) != wire->size())
    return processMeshCache().drop(identity, source), std::nullopt;
  size_t at = 0;
  Received r = receive(
      [&](void* data, size_t n) {
        if (n > wire->size() - at) return false;
        std::memcpy(data, wire->data() + at, n);
        at += n;
        return true;
      },
      limits);
  const bool whole = r.complete && r.problem.empty() && at == wire->size() && importedMeshDefect(r.mesh).empty();
  if (!whole) {
    processMeshCache().drop(identity, source);
    return std::nullopt;
  }
  processMeshCache().used(identity, source);
  return std::move(r.mesh);
}

// The file's bytes when it is small enough to be remembered, else nothing.
std::optional<std::string> memoBytes(const std::string& path, std::uintmax_t size) {
  if (size > ImportMemo::kMaxFileBytes) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  std::string bytes(static_cast<size_t>(size), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size)) || in.peek() != std::char_traits<char>::eof())
    return std::nullopt;  // changed while being read: import it as it comes
  return bytes;
}

}  // namespace

std::string meshImporterPath() { return helperExecutablePath("graspsim_mesh_import", GRASPSIM_MESH_IMPORTER); }

bool isAllowedMeshExtension(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return std::find(kAllowed.begin(), kAllowed.end(), ext) != kAllowed.end();
}

std::string allowedMeshExtensions() {
  std::string s;
  for (const char* e : kAllowed) s += (s.empty() ? "" : ", ") + std::string(e);
  return s;
}

TriMesh importMesh(const std::string& path, const SourceLoc& where, const MeshImportLimits& limits) {
  return importRepairedMesh(path, where, limits).surface;
}

ImportedMesh importRepairedMesh(const std::string& path, const SourceLoc& where, const MeshImportLimits& limits) {
  auto fail = [&](const std::string& what) { throw InputError(where, "mesh '" + path + "': " + what); };
  if (!isAllowedMeshExtension(path))
    fail("unsupported format '" + lowerExtension(path) + "' (allowed: " + allowedMeshExtensions() + ")");
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail("no such file");
  const auto size = fs::file_size(path, ec);
  if (ec) fail("cannot read file size");
  if (size == 0) fail("file is empty");
  if (size > limits.max_file_bytes) fail("file is larger than " + std::to_string(limits.max_file_bytes >> 20) + " MiB");

  // This process's memo first, then the disk cache other processes share, then the helper.
  std::optional<std::string> bytes = memoBytes(path, size);
  if (bytes)
    if (std::optional<ImportedMesh> known = importMemo().find(path, *bytes, limits)) return std::move(*known);
  const std::string identity = bytes && processMeshCache().enabled() ? diskCacheIdentity(path, limits) : "";
  if (!identity.empty())
    if (std::optional<ImportedMesh> cached = cachedMesh(identity, *bytes, limits)) {
      importMemo().remember(path, std::move(*bytes), limits, *cached);
      return std::move(*cached);
    }
  std::string wire;
  ImportedMesh mesh = importInHelper(path, limits, fail, identity.empty() ? nullptr : &wire);
  if (std::string defect = importedMeshDefect(mesh); !defect.empty()) fail(defect);
  // The helper opened the file by its path: remembered only when the file still holds the bytes
  // read above, so a file rewritten meanwhile can never leave its new mesh under its old bytes.
  if (bytes && memoBytes(path, bytes->size()) == bytes) {
    if (!wire.empty()) processMeshCache().store(identity, *bytes, wire);
    importMemo().remember(path, std::move(*bytes), limits, mesh);
  }
  return mesh;
}

}  // namespace graspsim
