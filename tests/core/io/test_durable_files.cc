// JSON-lines files: the one reader's policy for torn and bad lines, and appends after a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace graspsim
