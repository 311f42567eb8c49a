#include "core/physics/engine_registry.h"

#include <map>
#include <mutex>

#include "core/common/error.h"

namespace graspsim {

namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, EngineFactory> factories;  // ordered by name
};

// Constructed on first use, so backends' static registrars may run before or after this file's
// own static initialisation.
Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void registerEngine(const std::string& name, EngineFactory factory) {
  GRASPSIM_CHECK(!name.empty(), "an engine needs a name");
  GRASPSIM_CHECK(factory != nullptr, "engine '" + name + "' registered without a factory");
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  GRASPSIM_CHECK(r.factories.emplace(name, factory).second, "engine '" + name + "' registered twice");
}

EngineFactory findEngine(const std::string& name) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = r.factories.find(name);
  return it == r.factories.end() ? nullptr : it->second;
}

std::vector<std::string> registeredEngines() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& entry : r.factories) names.push_back(entry.first);
  return names;
}

}  // namespace graspsim
