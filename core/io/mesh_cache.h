// Mesh imports remembered on disk, across processes. Every graspsim command and every campaign
// worker is a fresh process, and each mesh import is a helper process with assimp and CGAL's repair
// (~70 ms for a database object): a single `graspsim trial` imported the twelve meshes of the
// database for the blind planner's heights, and every campaign trial imported its own object
// again. This cache keeps what the helper sent for a file (its wire bytes, core/io/mesh_wire.h)
// next to that file's exact bytes and the identity of the import (which helper build, which
// limits, which format). An entry answers only for a file whose bytes are equal to the ones it
// holds, compared in full, under the same identity, so it can never stand for another file or a
// changed one; what it holds is checked on reading as the helper's output is, and an entry that
// does not read back whole is a miss (and is replaced by the next import's), never an error.
//
// Where: $GRASPSIM_MESH_CACHE when set ("off" turns the cache off), else
// $XDG_CACHE_HOME/graspsim/meshes, else $HOME/.cache/graspsim/meshes. A directory that cannot be
// made or written only means every import runs the helper: the cache is only ever a shortcut. Its
// total size is bounded (the least recently used entries go first).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace graspsim {

// Bounds of what is kept.
inline constexpr std::uint64_t kMeshCacheMaxSourceBytes = 16u << 20;  // [bytes] files above this are not cached
inline constexpr std::uint64_t kMeshCacheMaxWireBytes = 64u << 20;    // [bytes] nor are larger imports
inline constexpr std::uint64_t kMeshCacheMaxTotalBytes = 512u << 20;  // [bytes] the directory's default bound

class MeshCache {
 public:
  // A cache in `directory` ("" for none: every call below then does nothing).
  explicit MeshCache(std::string directory, std::uint64_t max_total_bytes = kMeshCacheMaxTotalBytes);

  const std::string& directory() const { return dir_; }
  bool enabled() const { return !dir_.empty(); }

  // The wire bytes stored for (identity, source), or nothing.
  std::optional<std::string> find(const std::string& identity, const std::string& source) const;
  // Stores them (replacing an entry atomically: a reader sees the old one or the new one); does
  // nothing when the sizes are over the bounds or the write fails. May prune the directory.
  void store(const std::string& identity, const std::string& source, const std::string& wire) const;
  // Marks the entry as just used (its modification time: the pruning removes the least recently
  // used first), once its wire bytes have read back as a mesh.
  void used(const std::string& identity, const std::string& source) const;
  // Removes the entry for (identity, source): its wire bytes did not read back as a mesh.
  void drop(const std::string& identity, const std::string& source) const;

 private:
  std::string entryPath(const std::string& identity, const std::string& source) const;
  void prune(const std::string& keep) const;  // keep: the entry just written

  std::string dir_;
  std::uint64_t max_total_bytes_;
};

// The process's cache, in the directory the environment names (above). Decided once per process.
const MeshCache& processMeshCache();

// "<size> <64-bit hash of the content>" of a program file, for an identity that changes with its
// build but not with where it is copied to; "" when it cannot be read.
std::string programFingerprint(const std::string& path);

}  // namespace graspsim
