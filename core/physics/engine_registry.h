// The physics engines linked into this program. Core names none of them: each backend library
// (core/physics/bullet/, core/physics/ode/) registers its factory under its name from a static
// EngineRegistrar when it is linked (the graspsim_engines target links every built backend whole,
// so the registrar's object file is never dropped). availableEngines() and createPhysicsEngine()
// (physics_engine.h) read this registry; the contract a backend implements is core/physics/README.md.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/physics/physics_engine.h"

namespace graspsim {

using EngineFactory = std::unique_ptr<PhysicsEngine> (*)(SceneModelPtr, const PhysicsConfig&);

// Adds `factory` under `name`. A bug (std::logic_error) for an empty name, a null factory or a
// name already registered. Safe to call during static initialisation and from any thread.
void registerEngine(const std::string& name, EngineFactory factory);

// The factory registered under `name`, or nullptr.
EngineFactory findEngine(const std::string& name);

// Registered names in alphabetical order, so the list does not depend on the order in which the
// linker ran the backends' static initialisers.
std::vector<std::string> registeredEngines();

// A backend defines one at namespace scope in its engine's source file:
//   const EngineRegistrar kRegistrar("name", &makeNameEngine);
struct EngineRegistrar {
  EngineRegistrar(const char* name, EngineFactory factory) { registerEngine(name, factory); }
};

}  // namespace graspsim
