#include "core/io/mesh_cache.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include <unistd.h>

namespace graspsim {

namespace fs = std::filesystem;

namespace {

// An entry file: this header (native byte order: the cache belongs to one machine), then the
// identity, the source file's bytes and the wire bytes, back to back.
constexpr char kEntryMagic[8] = {'G', 'S', 'M', 'C', 'A', 'C', 'H', 'E'};
constexpr std::uint32_t kEntryVersion = 1;
constexpr std::uint64_t kMaxIdentityBytes = 4096;

struct EntryHeader {
  char magic[8];
  std::uint32_t version;
  std::uint32_t reserved;
  std::uint64_t identity_bytes, source_bytes, wire_bytes;
};

std::string defaultDirectory() {
  if (const char* set = std::getenv("GRASPSIM_MESH_CACHE"); set && *set) {
    const std::string value = set;
    return value == "off" || value == "0" || value == "none" ? "" : value;
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "graspsim" / "meshes").string();
  if (const char* home = std::getenv("HOME"); home && *home)
    return (fs::path(home) / ".cache" / "graspsim" / "meshes").string();
  return "";
}

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull, kFnvPrime = 1099511628211ull;

// FNV-1a 64 of `s`, continuing from `h`, then a separator so that ("ab", "c") and ("a", "bc") differ.
std::uint64_t fnvMix(std::uint64_t h, const std::string& s) {
  for (unsigned char c : s) h = (h ^ c) * kFnvPrime;
  return (h ^ 0xffu) * kFnvPrime;
}

std::string hex64(std::uint64_t h) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

// The hash of identity and source names the entry's file only: two inputs sharing a name can only
// replace each other's entry; the full comparison on reading decides a hit.
std::string entryName(const std::string& identity, const std::string& source) {
  return hex64(fnvMix(fnvMix(kFnvOffset, identity), source)) + ".mesh";
}

bool readExactly(std::ifstream& in, std::string& out, std::uint64_t n) {
  out.resize(n);
  return static_cast<bool>(in.read(out.data(), static_cast<std::streamsize>(n)));
}

}  // namespace

MeshCache::MeshCache(std::string directory, std::uint64_t max_total_bytes)
    : dir_(std::move(directory)), max_total_bytes_(max_total_bytes) {}

std::string MeshCache::entryPath(const std::string& identity, const std::string& source) const {
  return (fs::path(dir_) / entryName(identity, source)).string();
}

// Least recently used first (used() touches an entry), until the directory is under 3/4 of its
// bound; an entry another process removed meanwhile is simply gone.
void MeshCache::prune(const std::string& keep) const {
  const fs::path dir = dir_;
  struct Entry {
    fs::path path;
    fs::file_time_type used;
    std::uintmax_t bytes;
  };
  std::vector<Entry> entries;
  std::uintmax_t total = 0;
  std::error_code ec;
  const auto stale = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code e1, e2;
    if (it->path().filename().string().find(".mesh.tmp.") != std::string::npos) {
      // Left by a writer that died before its rename; an hour is far past any write.
      if (it->last_write_time(e1) < stale && !e1) fs::remove(it->path(), e2);
      continue;
    }
    if (it->path().extension() != ".mesh") continue;
    const auto bytes = it->file_size(e1);
    const auto used = it->last_write_time(e2);
    if (e1 || e2) continue;
    total += bytes;
    if (it->path() != keep) entries.push_back({it->path(), used, bytes});  // the entry just written stays
  }
  if (total <= max_total_bytes_) return;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
  for (const Entry& e : entries) {
    if (total <= max_total_bytes_ / 4 * 3) break;
    fs::remove(e.path, ec);
    total -= e.bytes;
  }
}

std::string programFingerprint(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec || size == 0) return "";
  std::ifstream in(path, std::ios::binary);
  std::string bytes(size, '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size))) return "";
  return std::to_string(bytes.size()) + " " + hex64(fnvMix(kFnvOffset, bytes));
}

const MeshCache& processMeshCache() {
  static const MeshCache cache(defaultDirectory());
  return cache;
}

std::optional<std::string> MeshCache::find(const std::string& identity, const std::string& source) const {
  if (!enabled() || identity.size() > kMaxIdentityBytes) return std::nullopt;
  const fs::path path = entryPath(identity, source);
  std::ifstream in(path, std::ios::binary);
  EntryHeader h{};
  if (!in || !in.read(reinterpret_cast<char*>(&h), sizeof h)) return std::nullopt;
  if (std::memcmp(h.magic, kEntryMagic, sizeof kEntryMagic) != 0 || h.version != kEntryVersion ||
      h.identity_bytes != identity.size() || h.source_bytes != source.size() || h.wire_bytes > kMeshCacheMaxWireBytes)
    return std::nullopt;
  std::string stored_identity, stored_source, wire;
  if (!readExactly(in, stored_identity, h.identity_bytes) || stored_identity != identity) return std::nullopt;
  if (!readExactly(in, stored_source, h.source_bytes) || stored_source != source) return std::nullopt;
  if (!readExactly(in, wire, h.wire_bytes) || in.peek() != std::char_traits<char>::eof()) return std::nullopt;
  return wire;
}

void MeshCache::used(const std::string& identity, const std::string& source) const {
  if (!enabled()) return;
  std::error_code ec;
  fs::last_write_time(entryPath(identity, source), fs::file_time_type::clock::now(), ec);
}

void MeshCache::store(const std::string& identity, const std::string& source, const std::string& wire) const {
  if (!enabled() || identity.size() > kMaxIdentityBytes || source.size() > kMeshCacheMaxSourceBytes ||
      wire.size() > kMeshCacheMaxWireBytes)
    return;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) return;
  EntryHeader h{};
  std::memcpy(h.magic, kEntryMagic, sizeof kEntryMagic);
  h.version = kEntryVersion;
  h.identity_bytes = identity.size();
  h.source_bytes = source.size();
  h.wire_bytes = wire.size();
  // A temporary name of this process and thread, renamed into place: a concurrent reader sees the
  // old entry or the new one. No fsync: an entry lost or torn by a crash only reads as a miss.
  static std::atomic<unsigned> counter{0};
  const std::string path = entryPath(identity, source);
  // The host too: on a shared home directory two machines' processes can have the same pid.
  char host[64] = {};
  ::gethostname(host, sizeof host - 1);
  const fs::path temp = path + ".tmp." + host + "." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    out << identity << source << wire;
    if (!out.flush()) {
      out.close();
      fs::remove(temp, ec);
      return;
    }
  }
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ec);
    return;
  }
  prune(path);
}

void MeshCache::drop(const std::string& identity, const std::string& source) const {
  if (!enabled()) return;
  std::error_code ec;
  fs::remove(entryPath(identity, source), ec);
}

}  // namespace graspsim
