// The runtime engine registry (core/physics/engine_registry.h): the engines this build made are
// registered (a registrar the linker dropped would otherwise show up only as skipped engine tests),
// in a fixed order, and misuse is refused without changing what is registered.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/physics/engine_registry.h"
#include "tests/core/physics/engine_rig.h"

namespace graspsim {
namespace {

// GRASPSIM_BUILT_ENGINES: the engines CMake built, comma-separated (tests/core/CMakeLists.txt).
std::vector<std::string> builtEngines() {
  std::vector<std::string> names;
  std::istringstream in(GRASPSIM_BUILT_ENGINES);
  for (std::string name; std::getline(in, name, ',');) names.push_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

TEST(EngineRegistry, EveryBuiltEngineIsRegisteredInAlphabeticalOrder) {
  const std::vector<std::string> names = availableEngines();
  EXPECT_EQ(names, builtEngines());
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const std::string& name : names) EXPECT_NE(findEngine(name), nullptr) << name;
  EXPECT_EQ(findEngine("no_such_engine"), nullptr);
}

TEST(EngineRegistry, RefusesEmptyNamesNullFactoriesAndSecondRegistrations) {
  const std::vector<std::string> before = availableEngines();
  EXPECT_THROW(registerEngine("", findEngine(before.empty() ? "" : before.front())), std::logic_error);
  EXPECT_THROW(registerEngine("null_factory", nullptr), std::logic_error);
  for (const std::string& name : before) EXPECT_THROW(registerEngine(name, findEngine(name)), std::logic_error) << name;
  EXPECT_EQ(availableEngines(), before);
}

TEST(EngineRegistry, UnknownEngineIsAnInputErrorListingTheAvailableOnes) {
  PhysicsConfig config;
  config.engine = "no_such_engine";
  const auto model = loadSceneString(test::scene(test::kTable));
  try {
    createPhysicsEngine(model, config);
    FAIL() << "no error for an unknown engine";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'no_such_engine'"), std::string::npos) << what;
    for (const std::string& name : availableEngines()) EXPECT_NE(what.find(name), std::string::npos) << what;
  }
}

TEST(EngineRegistry, EachRegisteredEngineCreatesAnEngineOfItsName) {
  const auto model = loadSceneString(test::scene(test::kTable));
  for (const std::string& name : availableEngines()) {
    PhysicsConfig config;
    config.engine = name;
    EXPECT_EQ(createPhysicsEngine(model, config)->name(), name);
  }
}

}  // namespace
}  // namespace graspsim
