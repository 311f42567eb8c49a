// The disk cache of mesh imports (core/io/mesh_cache.h) answers only for the very bytes and identity
// it stored, reads anything else (other bytes, a torn or foreign file) as a miss, and stays under
// its size bound.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/mesh_cache.h"
#include "tests/core/io/temp_dir.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

class MeshCacheTest : public test::TempDir {
 protected:
  std::vector<fs::path> entries() const {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir_ / "cache")) out.push_back(e.path());
    return out;
  }
  std::string cacheDir() const { return (dir_ / "cache").string(); }
};

TEST_F(MeshCacheTest, AStoredImportComesBackForTheSameBytesAndIdentityOnly) {
  const MeshCache cache(cacheDir());
  const std::string wire(1000, '\x7f');
  cache.store("helper A\nformat .obj\n", "v 0 0 0\n", wire);
  ASSERT_EQ(entries().size(), 1u);
  EXPECT_EQ(cache.find("helper A\nformat .obj\n", "v 0 0 0\n"), wire);
  EXPECT_FALSE(cache.find("helper B\nformat .obj\n", "v 0 0 0\n"));  // another helper build
  EXPECT_FALSE(cache.find("helper A\nformat .obj\n", "v 0 0 1\n"));  // a changed file
  EXPECT_FALSE(cache.find("helper A\nformat .obj\n", "v 0 0 0\n\n"));
  // Another process's cache in the same directory sees the entry.
  EXPECT_EQ(MeshCache(cacheDir()).find("helper A\nformat .obj\n", "v 0 0 0\n"), wire);
}

TEST_F(MeshCacheTest, TornOrForeignEntriesAreMisses) {
  const MeshCache cache(cacheDir());
  cache.store("id", "source", std::string(4096, 'w'));
  const fs::path entry = entries().at(0);
  const auto whole = fs::file_size(entry);
  fs::resize_file(entry, whole - 1);  // a write cut short
  EXPECT_FALSE(cache.find("id", "source"));
  std::ofstream(entry, std::ios::binary | std::ios::app) << "xx";  // one byte too many
  EXPECT_FALSE(cache.find("id", "source"));
  std::ofstream(entry, std::ios::binary | std::ios::trunc) << "not a cache entry at all";
  EXPECT_FALSE(cache.find("id", "source"));
  cache.store("id", "source", "wire");  // replaced whole
  EXPECT_EQ(cache.find("id", "source"), "wire");
  cache.drop("id", "source");
  EXPECT_FALSE(cache.find("id", "source"));
  EXPECT_TRUE(entries().empty());
}

TEST_F(MeshCacheTest, TheDirectoryStaysUnderItsBoundDroppingTheLeastRecentlyUsed) {
  const MeshCache cache(cacheDir(), 10'000);
  const std::string wire(3000, 'w');
  cache.store("id", "first", wire);
  cache.store("id", "second", wire);
  fs::last_write_time(entries().at(0), fs::file_time_type::clock::now() - std::chrono::hours(2));
  fs::last_write_time(entries().at(1), fs::file_time_type::clock::now() - std::chrono::hours(2));
  ASSERT_TRUE(cache.find("id", "first"));
  cache.used("id", "first");  // now the most recent
  cache.store("id", "third", wire);
  cache.store("id", "fourth", wire);  // over 10000 bytes: pruned to 7500
  std::uintmax_t total = 0;
  for (const fs::path& e : entries()) total += fs::file_size(e);
  EXPECT_LE(total, 7500u);
  EXPECT_FALSE(cache.find("id", "second"));  // the least recently used went first
  EXPECT_TRUE(cache.find("id", "fourth"));
}

TEST_F(MeshCacheTest, OversizedImportsAndAnOffCacheStoreNothing) {
  const MeshCache cache(cacheDir());
  cache.store("id", std::string(kMeshCacheMaxSourceBytes + 1, 's'), "wire");
  EXPECT_FALSE(fs::exists(cacheDir()) && !entries().empty());
  const MeshCache off("");
  EXPECT_FALSE(off.enabled());
  off.store("id", "source", "wire");
  EXPECT_FALSE(off.find("id", "source"));
}

}  // namespace
}  // namespace graspsim
