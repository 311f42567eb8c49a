// Scene loading is bounded: nesting depth, include count and bytes, one value per attribute,
// UTF-8 text, and files only from the allowed directories. Each refusal names file and line.
#include <gtest/gtest.h>

#include <chrono>

#include "core/io/scene_xml.h"
#include "core/io/utf8.h"
#include "tests/core/io/temp_dir.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

using SceneLimits = test::TempDir;

std::string loadError(const std::string& path, const SceneLoadOptions& options = {}) {
  try {
    loadScene(path, options);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

std::string wrap(const std::string& inner) { return "<graspsim>\n" + inner + "\n</graspsim>\n"; }

const char* kBox = "<body name='box' kind='fixed'><geom type='box' size='1 1 1'/></body>";

TEST_F(SceneLimits, DeepNestingIsRefusedBeforeTheReaderRecurses) {
  // 10000 nested bodies overflowed the reader's stack.
  std::string xml = "<graspsim>\n";
  for (int i = 0; i < 10000; ++i) xml += "<body name='b" + std::to_string(i) + "' kind='rigid'>\n";
  for (int i = 0; i < 10000; ++i) xml += "</body>";
  const std::string err = loadError(write("deep.xml", xml + "\n</graspsim>\n"));
  // The root is depth 1, so body b63 (line 65) is the first element deeper than 64.
  EXPECT_NE(err.find("deep.xml:65: <body> is nested 65 elements deep (through includes), more than the limit 64"),
            std::string::npos)
      << err.substr(0, 300);
}

TEST_F(SceneLimits, NestingDepthCountsThroughIncludes) {
  write("part.xml", wrap("<body name='a' kind='fixed'>\n<body name='b' kind='fixed'/></body>"));
  const std::string top = write("top.xml", wrap("<include file='part.xml'/>"));
  SceneLoadOptions options;
  options.max_element_depth = 4;  // top: graspsim 1, include 2; part: graspsim 3, a 4, b 5
  EXPECT_NE(loadError(top, options).find("part.xml:3: <body> is nested 5 elements deep"), std::string::npos)
      << loadError(top, options);
  options.max_element_depth = 5;
  EXPECT_EQ(loadError(top, options), "");
}

TEST_F(SceneLimits, AnIncludeBombStopsAtTheIncludeLimit) {
  // Eight includes per level, seven levels: 2.4 million files to read without the limit.
  for (int level = 0; level < 7; ++level) {
    std::string items;
    for (int k = 0; k < 8; ++k) items += "<include file='l" + std::to_string(level + 1) + ".xml'/>\n";
    write("l" + std::to_string(level) + ".xml", wrap(items));
  }
  write("l7.xml", wrap(""));
  const auto t0 = std::chrono::steady_clock::now();
  const std::string err = loadError((dir_ / "l0.xml").string());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
  EXPECT_NE(err.find("goes past the 1000 includes one scene load may follow"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), std::string::npos) << "one message, not one per skipped include: " << err.substr(0, 500);
  SceneLoadOptions options;
  options.max_includes = 3;  // depth first: l0 -> l1 -> l2 -> l3, and l3's first include is the fourth
  EXPECT_NE(loadError((dir_ / "l0.xml").string(), options).find("l3.xml:2: including '" + (dir_ / "l4.xml").string()),
            std::string::npos)
      << loadError((dir_ / "l0.xml").string(), options);
}

TEST_F(SceneLimits, TheBytesOfAllFilesOfALoadAreBounded) {
  write("a.xml", wrap("<!--" + std::string(600, 'a') + "-->"));
  write("b.xml", wrap("<!--" + std::string(600, 'b') + "-->"));
  const std::string top = write("top.xml", wrap("<include file='a.xml'/>\n<include file='b.xml'/>"));
  SceneLoadOptions options;  // 71 + 631 + 631 bytes
  options.max_total_bytes = 1000;
  EXPECT_NE(loadError(top, options).find("top.xml:3: reading '"), std::string::npos) << loadError(top, options);
  EXPECT_NE(loadError(top, options).find("b.xml' takes the scene files of this load past"), std::string::npos);
  options.max_total_bytes = 1333;
  EXPECT_EQ(loadError(top, options), "");
}

TEST_F(SceneLimits, AnAttributeGivenTwiceIsAnError) {
  const std::string file =
      write("dup.xml", wrap("<body name='a' kind='rigid'\n density='1000' density='-5'><geom type='box' size='1 1 1'/></body>"));
  EXPECT_NE(loadError(file).find("dup.xml:2: <body> gives attribute 'density' more than once"), std::string::npos)
      << loadError(file);
}

TEST(Utf8, FindsTheFirstMalformedByte) {
  EXPECT_EQ(findInvalidUtf8("plain, caf\xC3\xA9, \xE2\x86\x92, \xF0\x9F\x98\x80"), std::string::npos);
  EXPECT_EQ(findInvalidUtf8("caf\xE9"), 3u);              // Latin-1, not UTF-8
  EXPECT_EQ(findInvalidUtf8("a\xC0\xAF"), 1u);            // overlong '/'
  EXPECT_EQ(findInvalidUtf8("ab\xED\xA0\x80"), 2u);       // a UTF-16 surrogate
  EXPECT_EQ(findInvalidUtf8("\xF4\x90\x80\x80"), 0u);     // above U+10FFFF
  EXPECT_EQ(findInvalidUtf8("ok\xE2\x86"), 2u);           // cut short
  EXPECT_EQ(findInvalidUtf8(std::string("a\0b", 3)), 1u);  // NUL
}

TEST_F(SceneLimits, SceneTextMustBeUtf8) {
  const std::string file = write("latin1.xml", wrap("<!-- fine -->\n<body name='caf\xE9' kind='fixed'/>"));
  EXPECT_NE(loadError(file).find("latin1.xml:3: invalid UTF-8 (byte 0xE9) at column 16"), std::string::npos)
      << loadError(file);
  EXPECT_EQ(loadError(write("utf8.xml", wrap("<body name='caf\xC3\xA9' kind='fixed'/>"))), "");
}

class AllowedDirsTest : public test::TempDir {
 protected:
  void SetUp() override {
    TempDir::SetUp();
    write("outside/secret.xml", wrap(kBox));
    write("outside/wedge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write("scenes/parts/part.xml", wrap(kBox));
    fs::create_symlink(dir_ / "outside/secret.xml", dir_ / "scenes/link_out.xml");
    fs::create_symlink(dir_ / "scenes/parts/part.xml", dir_ / "scenes/link_in.xml");
    fs::create_symlink(dir_ / "outside/wedge.obj", dir_ / "scenes/wedge.obj");
    fs::create_directories(dir_ / "scenes-old");
    write("scenes-old/old.xml", wrap(kBox));
  }
  std::string scene(const std::string& inner) { return write("scenes/top.xml", wrap(inner)); }
};

TEST_F(AllowedDirsTest, IncludesAndMeshesOutsideAreRefusedAfterResolvingLinks) {
  const std::string outside = (dir_ / "outside/secret.xml").string();
  for (const std::string& include : {outside, std::string("../outside/secret.xml"), std::string("link_out.xml"),
                                     std::string("../scenes-old/old.xml"), std::string("/etc/passwd")}) {
    const std::string err = loadError(scene("<include file='" + include + "'/>"));
    EXPECT_NE(err.find("top.xml:2: include '"), std::string::npos) << include << ": " << err;
    EXPECT_NE(err.find("outside the directories this scene may read from"), std::string::npos) << include << ": " << err;
  }
  const std::string err = loadError(scene("<body name='w' kind='fixed'><geom type='mesh' file='wedge.obj'/></body>"));
  EXPECT_NE(err.find("top.xml:2: mesh '"), std::string::npos) << err;
  EXPECT_NE(err.find("wedge.obj' resolves to '" + fs::canonical(dir_ / "outside/wedge.obj").string() + "', outside"),
            std::string::npos)
      << err;
}

TEST_F(AllowedDirsTest, InsideLinksAndExplicitlyAllowedDirectoriesLoad) {
  EXPECT_EQ(loadError(scene("<include file='link_in.xml'/>")), "");
  EXPECT_EQ(loadError(scene("<include file='parts/part.xml'/>")), "");
  SceneLoadOptions wider;
  wider.allowed_dirs.push_back((dir_ / "outside").string());
  EXPECT_EQ(loadError(scene("<include file='link_out.xml'/>"), wider), "");
  EXPECT_EQ(loadError(scene("<body name='w' kind='fixed'><geom type='mesh' file='wedge.obj'/></body>"), wider), "");
}

TEST(SceneLimitsDefaults, TheBundledAssetsAreAlwaysReadable) {
  // The bundled scenes include across assets/ (scenes/ -> environment/, robots/).
  EXPECT_NO_THROW(loadScene(std::string(GRASPSIM_ASSET_DIR) + "/scenes/robot_cell.xml"));
  SceneLoadOptions none;
  none.allowed_dirs.clear();
  EXPECT_THROW(loadScene(std::string(GRASPSIM_ASSET_DIR) + "/scenes/robot_cell.xml", none), InputError);
}

}  // namespace
}  // namespace graspsim
