// Configuration files: YAML maps to the same JSON a JSON file gives; errors name file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.h"
#include "core/io/config_file.h"

namespace graspsim {
namespace {

using json = nlohmann::json;

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("graspsim_cfg_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(ConfigFile, YamlAndJsonGiveTheSameValue) {
  const std::string yaml = writeTemp("c.yaml",
                                     "# comment\nname: seed-experiment\nobjects: [block, 'ball']\nsupports: [0, 1, 2]\n"
                                     "trial:\n  lift_height: 0.10\n  hold_time: 1\nreports: true\nplanner: {}\n");
  const std::string js = writeTemp("c.json",
                                   R"({"name": "seed-experiment", "objects": ["block", "ball"], "supports": [0, 1, 2],
                                       "trial": {"lift_height": 0.10, "hold_time": 1}, "reports": true, "planner": {}})");
  EXPECT_EQ(readConfigFile(yaml), readConfigFile(js));
}

TEST(ConfigFile, YamlScalarsFollowTheCoreSchema) {
  const json j = yamlToJson("a: 1\nb: -2.5e-3\nc: true\nd: ~\ne: '1'\nf: \"true\"\ng: 1,5\nh: .nan\ni: .5\nj: +7\n", "t");
  EXPECT_TRUE(j["a"].is_number_integer());
  EXPECT_EQ(j["a"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(j["b"].get<double>(), -2.5e-3);
  EXPECT_EQ(j["c"], true);
  EXPECT_TRUE(j["d"].is_null());
  EXPECT_EQ(j["e"], "1");     // quoted: a string
  EXPECT_EQ(j["f"], "true");  // quoted: a string
  EXPECT_EQ(j["g"], "1,5");   // not a number: a string, so a numeric field rejects it by name
  EXPECT_EQ(j["h"], ".nan");
  EXPECT_DOUBLE_EQ(j["i"].get<double>(), 0.5);
  EXPECT_EQ(j["j"].get<int>(), 7);
}

int lineOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.diagnostics().empty() ? -1 : e.diagnostics().front().where.line;
  }
  return -2;
}

TEST(ConfigFile, ErrorsNameTheLine) {
  EXPECT_EQ(lineOf([] { yamlToJson("a: 1\nb: [1, 2\nc: 3\n", "t.yaml"); }), 3);  // unclosed list: noticed on the next line
  EXPECT_EQ(lineOf([] { yamlToJson("a: 1\nb: 2\na: 3\n", "t.yaml"); }), 3);       // duplicate key
  const std::string bad = writeTemp("bad.json", "{\n  \"a\": 1,\n  \"b\": ]\n}\n");
  EXPECT_EQ(lineOf([&] { readConfigFile(bad); }), 3);
  try {
    readConfigFile(bad);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(readConfigFile("/nonexistent/c.yaml"), InputError);
  EXPECT_THROW(yamlToJson("a: 1\n---\nb: 2\n", "two docs"), InputError);
  EXPECT_THROW(yamlToJson("? [1, 2]\n: x\n", "complex key"), InputError);
  // Hostile or out-of-range input is an error naming the line, never a crash or a silent value.
  EXPECT_EQ(lineOf([] { yamlToJson("a: 1\nobjects: &x [*x]\n", "alias.yaml"); }), 2);
  EXPECT_THROW(yamlToJson("a: &a [1,1,1,1,1,1,1,1,1,1]\nb: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a,*a]\nc: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b,*b]\n"
                          "d: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c,*c]\ne: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d,*d]\nf: [*e,*e,*e,*e,*e,*e,*e,*e,*e,*e]\n",
                          "laughs.yaml"),
               InputError);
  EXPECT_EQ(lineOf([] { yamlToJson("seeds: [1]\nx: 1e999\n", "big.yaml"); }), 2);
  EXPECT_THROW(yamlToJson("x: 1e-400\n", "small.yaml"), InputError);
  const std::string huge = writeTemp("huge.json", "{\"seeds\": [1e999]}");
  EXPECT_THROW(readConfigFile(huge), InputError);
}

}  // namespace
}  // namespace graspsim
