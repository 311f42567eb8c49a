// The strict field reader: accepted values come back exactly, and every kind of bad value is an
// InputError naming the file and the full field path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/common/error.h"
#include "core/io/config_file.h"
#include "core/io/strict_json.h"

namespace graspsim {
namespace {

using json = nlohmann::json;

// The one diagnostic `read` throws: its file and message.
Diagnostic errorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().size(), 1u) << e.what();
    return e.diagnostics().front();
  }
  return {SourceLoc{"(no error)", 0}, "(no error)"};
}

// Reading `field` of {"f": value} (within "outer" of c.yaml) fails with "outer.f: <message>".
void expectRejected(const json& value, const std::function<void(FieldReader&)>& read, const std::string& message) {
  const json doc = {{"outer", {{"f", value}}}};
  const Diagnostic d = errorOf([&] {
    FieldReader root(doc, "c.yaml");
    FieldReader outer = root.object("outer");
    read(outer);
  });
  EXPECT_EQ(d.where.file, "c.yaml") << value.dump();
  EXPECT_EQ(d.message, "outer.f: " + message) << value.dump();
}

TEST(FieldPath, NamesNestedFieldsAndElements) {
  const FieldPath root("s.yaml");
  EXPECT_EQ((root / "campaign" / "control" / "b2").path, "campaign.control.b2");
  EXPECT_EQ((root / "trials")[3].path, "trials[3]");
  EXPECT_EQ(((root / "trials")[3] / "object").path, "trials[3].object");
  EXPECT_EQ(root.message("broken"), "broken");
  EXPECT_EQ((root / "step").message("must be > 0"), "step: must be > 0");
  const Diagnostic d = errorOf([&] { (root / "step").fail("must be > 0"); });
  EXPECT_EQ(d.str(), "s.yaml: step: must be > 0");
}

TEST(FieldReader, AcceptedValuesComeBackExactly) {
  const json doc = json::parse(R"({"x": 0.125, "whole": 2, "tiny": 1e-300, "neg": -7, "big": 18446744073709551615,
    "flag": false, "name": "ode", "kind": "view_cone", "v": [1, -0.5, 3e8], "names": ["a", "b"], "ints": [3, -4],
    "child": {"y": 4.5}, "list": [{"z": 1}, {"z": 2}]})");
  FieldReader r(doc, "ok.json");
  EXPECT_EQ(r.number("x"), 0.125);
  EXPECT_EQ(r.number("whole"), 2.0);  // an integer is a number too
  EXPECT_EQ(r.number("tiny", 9.0), 1e-300);
  EXPECT_EQ(r.integer("neg", 0), -7);
  EXPECT_EQ(r.integer<std::uint64_t>("big", 0), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(r.boolean("flag", true), false);
  EXPECT_EQ(r.string("name"), "ode");
  EXPECT_EQ(r.choice("kind", {"prism", "view_cone"}, "prism"), "view_cone");
  EXPECT_EQ(r.numbers("v", Length::exactly(3)), (std::vector<double>{1, -0.5, 3e8}));
  EXPECT_EQ(r.strings("names", {}), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(r.integers<int>("ints", {}), (std::vector<int>{3, -4}));
  FieldReader child = r.object("child");
  EXPECT_EQ(child.number("y"), 4.5);
  child.finish();
  std::vector<double> z;
  for (FieldReader& e : r.objects("list")) z.push_back(e.number("z"));
  EXPECT_EQ(z, (std::vector<double>{1, 2}));
  EXPECT_NO_THROW(r.finish());
}

TEST(FieldReader, AbsentOptionalFieldsGiveTheirFallback) {
  const json doc = json::object();
  FieldReader r(doc, "empty.json");
  EXPECT_EQ(r.number("x", 0.5), 0.5);
  EXPECT_EQ(r.integer("n", 12), 12);
  EXPECT_EQ(r.boolean("flag", true), true);
  EXPECT_EQ(r.string("s", "fallback"), "fallback");
  EXPECT_EQ(r.choice("kind", {"a", "b"}, "b"), "b");
  EXPECT_EQ(r.numbers("v", std::vector<double>{1, 2}), (std::vector<double>{1, 2}));
  EXPECT_EQ(r.integers<std::uint64_t>("seeds", {7}), (std::vector<std::uint64_t>{7}));
  EXPECT_TRUE(r.object("child").value().empty());
  EXPECT_FALSE(r.has("x"));
  EXPECT_NO_THROW(r.finish());
}

TEST(FieldReader, NumbersAreCheckedNotConverted) {
  auto number = [](FieldReader& r) { r.number("f", 0.0); };
  for (const json& bad : {json("1.5"), json(".nan"), json(true), json(nullptr), json::array({1}), json::object()})
    expectRejected(bad, number, "expected a number");
  // Values nlohmann can hold but no JSON text can (a caller's NaN or infinity).
  expectRejected(NAN, number, "must be finite");
  expectRejected(std::numeric_limits<double>::infinity(), number, "must be finite");
  expectRejected(0.0, [](FieldReader& r) { r.number("f", NumberRange::above(0)); }, "must be > 0");
  expectRejected(-0.1, [](FieldReader& r) { r.number("f", 1.0, NumberRange::atLeast(0)); }, "must be >= 0");
  expectRejected(1.0, [](FieldReader& r) { r.number("f", NumberRange{0, 1, false, true}); }, "must be in [0, 1)");
}

TEST(FieldReader, IntegersAreWholeAndWithinTheirType) {
  auto as_int = [](FieldReader& r) { r.integer("f", 0); };
  for (const json& bad : {json(0.5), json(2.0), json(true), json("3"), json(nullptr)})
    expectRejected(bad, as_int, "expected a whole number");
  expectRejected(1LL << 40, as_int, "expected a whole number in -2147483648..2147483647");
  expectRejected(json::parse("18446744073709551615"), as_int, "expected a whole number in -2147483648..2147483647");
  auto as_seed = [](FieldReader& r) { r.integer<std::uint64_t>("f", 1); };
  expectRejected(-1, as_seed, "expected a whole number >= 0");
  expectRejected(0.5, as_seed, "expected a whole number >= 0");
  auto in_range = [](FieldReader& r) { r.integer("f", 8, IntRange{3, 64}); };
  for (const json& bad : {json(2), json(65), json(-1), json(4.5)}) expectRejected(bad, in_range, "must be an integer in 3..64");
  // The bounds themselves are inside.
  const json doc = {{"lo", 3}, {"hi", 64}, {"max", std::numeric_limits<int>::max()}, {"min", std::numeric_limits<int>::min()}};
  FieldReader r(doc, "t");
  EXPECT_EQ(r.integer("lo", 0, IntRange{3, 64}), 3);
  EXPECT_EQ(r.integer("hi", 0, IntRange{3, 64}), 64);
  EXPECT_EQ(r.integer("max", 0), std::numeric_limits<int>::max());
  EXPECT_EQ(r.integer("min", 0), std::numeric_limits<int>::min());
}

TEST(FieldReader, OtherKindsNameTheirExpectation) {
  expectRejected("yes", [](FieldReader& r) { r.boolean("f", false); }, "expected true or false");
  expectRejected(5, [](FieldReader& r) { r.string("f", "x"); }, "expected a string");
  expectRejected(5, [](FieldReader& r) { r.string("f"); }, "expected a string");
  expectRejected("cone", [](FieldReader& r) { r.choice("f", {"prism", "view_cone"}, "prism"); },
                 "expected \"prism\" or \"view_cone\"");
  expectRejected("d", [](FieldReader& r) { r.choice("f", {"a", "b", "c"}, "a"); }, "expected one of \"a\", \"b\" or \"c\"");
  expectRejected(3, [](FieldReader& r) { r.object("f"); }, "expected an object (key: value pairs)");
  expectRejected(json::object(), [](FieldReader& r) { r.objects("f"); }, "expected a list");
  expectRejected(json::object(), [](FieldReader& r) { r.strings("f", {}); }, "expected a list");
}

TEST(FieldReader, NumberListsHaveTheirLength) {
  auto three = [](FieldReader& r) { r.numbers("f", Length::exactly(3)); };
  for (const json& bad : {json::array({1, 2}), json::array({1, 2, 3, 4}), json::array({0, nullptr, 0}), json(1.0)})
    expectRejected(bad, three, "expected 3 numbers");
  expectRejected(json::array({NAN, 0, 0}), three, "must be finite");
  expectRejected(json::array({"1"}), [](FieldReader& r) { r.numbers("f", std::vector<double>{}); }, "expected a list of numbers");
  expectRejected(json::array({1}), [](FieldReader& r) { r.numbers("f", Length{2, 7}); }, "expected 2 to 7 numbers");
  expectRejected(json::array(), [](FieldReader& r) { r.numbers("f", Length{1}); }, "expected at least 1 number");
}

TEST(FieldReader, ListElementsAreNamedByIndex) {
  const json doc = json::parse(R"({"objects": ["a", 1], "seeds": [1, 2, -3], "trials": [{"object": "a"}, 5, {"object": 2}]})");
  FieldReader r(doc, "c.yaml");
  EXPECT_EQ(errorOf([&] { r.strings("objects", {}); }).message, "objects[1]: expected a string");
  EXPECT_EQ(errorOf([&] { r.integers<std::uint64_t>("seeds", {}); }).message, "seeds[2]: expected a whole number >= 0");
  EXPECT_EQ(errorOf([&] { r.objects("trials"); }).message, "trials[1]: expected an object (key: value pairs)");
  const json ok = json::parse(R"({"trials": [{"object": "a"}, {"object": 2}]})");
  FieldReader r2(ok, "c.yaml");
  std::vector<FieldReader> trials = r2.objects("trials");
  EXPECT_EQ(trials[0].string("object"), "a");
  EXPECT_EQ(errorOf([&] { trials[1].string("object"); }).message, "trials[1].object: expected a string");
}

TEST(FieldReader, RequiredFieldsMustBeThere) {
  const json doc = {{"child", json::object()}};
  FieldReader r(doc, "q.json");
  EXPECT_EQ(errorOf([&] { r.number("rho"); }).message, "rho: required");
  FieldReader child = r.object("child");
  EXPECT_EQ(errorOf([&] { child.string("name"); }).message, "child.name: required");
  EXPECT_EQ(errorOf([&] { child.numbers("p", Length::exactly(3)); }).message, "child.p: required");
  EXPECT_EQ(errorOf([&] { r.objects("contacts"); }).message, "contacts: required");
}

TEST(FieldReader, KeysNobodyReadAreUnknown) {
  const json doc = json::parse(R"({"name": "x", "trail": {}, "trial": {"lift": 1}, "cases": [1]})");
  FieldReader r(doc, "c.yaml");
  r.string("name", "");
  EXPECT_TRUE(r.has("cases"));  // asking counts as reading
  FieldReader trial = r.object("trial");
  trial.number("lift_height", 0.1);
  const Diagnostic inner = errorOf([&] { trial.finish(); });
  EXPECT_EQ(inner.where.file, "c.yaml");
  EXPECT_EQ(inner.message, "trial: unknown field 'lift' (known: lift_height)");
  EXPECT_EQ(errorOf([&] { r.finish(); }).message, "unknown field 'trail' (known: name, cases, trial)");
  const json control = {{"grip", 1.0}};
  FieldReader c(control, FieldPath("c.yaml", "control"));
  c.number("b1", 0.0);
  EXPECT_EQ(errorOf([&] { c.finish("control parameter"); }).message, "control: unknown control parameter 'grip' (known: b1)");
}

TEST(FieldReader, NotAnObjectIsNamed) {
  const Diagnostic d = errorOf([] { FieldReader r(json::array({1}), "list.yaml"); });
  EXPECT_EQ(d.str(), "list.yaml: expected an object (key: value pairs)");
}

TEST(FieldReader, CollectingListsEveryProblemOnce) {
  const json doc = json::parse(R"({"contacts": [{"p": [1, 2]}, 7, {"p": [0, 0, 0], "q": 1}], "rho": "big", "extra": 0})");
  Diagnostics problems;
  FieldReader r(doc, "c.json", &problems);
  std::vector<std::vector<double>> points;
  for (FieldReader& c : r.objects("contacts")) {
    points.push_back(c.numbers("p", Length::exactly(3)));  // zeros after a problem
    c.finish();
  }
  EXPECT_EQ(r.number("rho", NumberRange::above(0)), 0.0);
  EXPECT_EQ(r.integer("edges", 8, IntRange{3, 64}), 8);
  r.finish();
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[1], (std::vector<double>{0, 0, 0}));
  std::vector<std::string> messages;
  for (const Diagnostic& d : problems.items()) {
    EXPECT_EQ(d.where.file, "c.json");
    messages.push_back(d.message);
  }
  // The element that is not an object is reported once (as the list is taken), not once per field.
  EXPECT_EQ(messages, (std::vector<std::string>{"contacts[1]: expected an object (key: value pairs)",
                                                "contacts[0].p: expected 3 numbers",
                                                "contacts[2]: unknown field 'q' (known: p)", "rho: expected a number",
                                                "unknown field 'extra' (known: contacts, rho, edges)"}));
  EXPECT_THROW(problems.throwIfAny(), InputError);
}

TEST(FieldReader, ValidateAtNamesTheFileAndObject) {
  const Diagnostic d = errorOf([] {
    validateAt(FieldPath("c.yaml", "control"),
               [] { throw InputError(SourceLoc{"grasp control", 0}, "'grip_effort' must be a finite number > 0"); });
  });
  EXPECT_EQ(d.str(), "c.yaml: control: 'grip_effort' must be a finite number > 0");
  EXPECT_NO_THROW(validateAt(FieldPath("c.yaml"), [] {}));
}

TEST(FieldReader, YamlFilesAreReadTheSameWay) {
  const auto path = std::filesystem::temp_directory_path() / ("graspsim_strict_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << "step: 0.5\nseeds: [1, 2.5]\nlog: yes\n";
  const json doc = readConfigFile(path.string());
  FieldReader r(doc, path.string());
  EXPECT_EQ(r.number("step"), 0.5);
  const Diagnostic seeds = errorOf([&] { r.integers<std::uint64_t>("seeds", {}); });
  EXPECT_EQ(seeds.str(), path.string() + ": seeds[1]: expected a whole number >= 0");
  EXPECT_EQ(errorOf([&] { r.boolean("log", false); }).message, "log: expected true or false");  // YAML 1.2: "yes" is a string
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace graspsim
