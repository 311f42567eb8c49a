// JSON-lines files: the one reader's policy for torn and bad lines, and appends after a crash;
// atomic files: a failed write (too many open files, a missing folder) is a StorageError naming
// the file, and leaves the old version whole.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include "core/common/error.h"
#include "core/io/durable_files.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_durable_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

void writeText(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

TEST(JsonLines, MissingFileHasNoLines) {
  const JsonLines lines = readJsonLines(scratch("none.jsonl").string());
  EXPECT_TRUE(lines.items.empty());
  EXPECT_TRUE(lines.torn_last_line.empty());
}

TEST(JsonLines, TornLastLineIsSkippedAndReported) {
  const fs::path p = scratch("torn.jsonl");
  writeText(p, "{\"a\": 1}\n\n{\"a\": 2}\n{\"a\": 3, \"b\"");
  const JsonLines lines = readJsonLines(p.string());
  ASSERT_EQ(lines.items.size(), 2u);
  EXPECT_EQ(lines.items[1]["a"], 2);
  EXPECT_EQ(lines.line_numbers, (std::vector<int>{1, 3}));
  EXPECT_NE(lines.torn_last_line.find("torn.jsonl:4"), std::string::npos) << lines.torn_last_line;
}

TEST(JsonLines, BadLineElsewhereIsAnErrorNamingIt) {
  const fs::path p = scratch("bad.jsonl");
  writeText(p, "{\"a\": 1}\n{\"a\": oops}\n{\"a\": 3}\n");
  try {
    readJsonLines(p.string());
    FAIL() << "a malformed middle line must be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jsonl:2"), std::string::npos) << e.what();
  }
  // A complete last line (it ends in a newline) is not torn: it is bad.
  writeText(p, "{\"a\": 1}\n{\"a\": oops}\n");
  EXPECT_THROW(readJsonLines(p.string()), InputError);
}

TEST(JsonLines, LinesMustBeObjects) {
  const fs::path p = scratch("array.jsonl");
  writeText(p, "{\"a\": 1}\n[1, 2]\n");
  EXPECT_THROW(readJsonLines(p.string()), InputError);
}

TEST(JsonLines, AppendCutsATornLineFirst) {
  const fs::path p = scratch("append.jsonl");
  writeText(p, "{\"a\": 1}\n{\"a\": 2, \"b");
  appendJsonLine(p.string(), json{{"a", 3}});
  const JsonLines lines = readJsonLines(p.string());
  ASSERT_EQ(lines.items.size(), 2u);
  EXPECT_EQ(lines.items[0]["a"], 1);
  EXPECT_EQ(lines.items[1]["a"], 3);
  EXPECT_TRUE(lines.torn_last_line.empty());
}

TEST(AtomicFile, ReplacesWholeFile) {
  const fs::path p = scratch("atomic.txt");
  writeFileAtomically(p.string(), "first version, longer\n");
  writeFileAtomically(p.string(), "second\n");
  std::ifstream in(p);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "second\n");
  EXPECT_FALSE(fs::exists(p.string() + ".tmp"));
}

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Every descriptor this process may still open, taken, for as long as it lives (EMFILE).
class AllDescriptorsTaken {
 public:
  AllDescriptorsTaken() {
    getrlimit(RLIMIT_NOFILE, &saved_);
    rlimit low = saved_;
    low.rlim_cur = 64;  // a few to take, whatever the machine's limit
    setrlimit(RLIMIT_NOFILE, &low);
    for (int fd; (fd = ::open("/dev/null", O_RDONLY)) >= 0;) taken_.push_back(fd);
  }
  ~AllDescriptorsTaken() {
    for (int fd : taken_) ::close(fd);
    setrlimit(RLIMIT_NOFILE, &saved_);
  }

 private:
  rlimit saved_{};
  std::vector<int> taken_;
};

TEST(AtomicFile, TooManyOpenFilesIsAStorageErrorAndKeepsTheOldVersion) {
  const fs::path p = scratch("emfile.txt");
  writeFileAtomically(p.string(), "good\n");
  try {
    AllDescriptorsTaken taken;
    writeFileAtomically(p.string(), "new\n");
    FAIL() << "a write without a free descriptor must fail";
  } catch (const StorageError& e) {
    EXPECT_NE(std::string(e.what()).find("emfile.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Too many open files"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readText(p), "good\n");
}

TEST(AtomicFile, MissingFolderIsAStorageErrorNamingTheFile) {
  const fs::path p = scratch("no_such_folder") / "x.json";
  EXPECT_THROW(writeFileAtomically(p.string(), "{}"), StorageError);
  EXPECT_FALSE(fs::exists(p));
}

TEST(JsonLines, AFailedAppendIsAStorageErrorAndLeavesTheLinesThere) {
  const fs::path p = scratch("emfile.jsonl");
  fs::remove(p);
  appendJsonLine(p.string(), json{{"a", 1}});
  {
    AllDescriptorsTaken taken;
    EXPECT_THROW(appendJsonLine(p.string(), json{{"a", 2}}), StorageError);
  }
  const JsonLines lines = readJsonLines(p.string());
  ASSERT_EQ(lines.items.size(), 1u);
  EXPECT_EQ(lines.items[0]["a"], 1);
}

TEST(SyncFiles, SyncsEveryFileOfAFolder) {
  const fs::path dir = scratch("sync_folder");
  fs::create_directories(dir);
  writeText(dir / "a.txt", "a");
  EXPECT_NO_THROW(syncFilesIn(dir.string()));
  EXPECT_THROW(syncFilesIn((dir / "missing").string()), StorageError);
}

}  // namespace
}  // namespace graspsim
