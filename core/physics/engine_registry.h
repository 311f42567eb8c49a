// The engines compiled into this build. Each backend provides a factory function declared here
// (without any engine header); engine_registry.cc lists those that CMake compiled in.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/physics/physics_engine.h"

namespace graspsim {

using EngineFactory = std::unique_ptr<PhysicsEngine> (*)(SceneModelPtr, const PhysicsConfig&);

struct EngineEntry {
  std::string name;
  EngineFactory create;
};

const std::vector<EngineEntry>& engineRegistry();

// Backend factories (core/physics/bullet/, core/physics/ode/). The contract they implement:
// core/physics/README.md (read it before writing a backend).
std::unique_ptr<PhysicsEngine> makeBulletEngine(SceneModelPtr model, const PhysicsConfig& config);
std::unique_ptr<PhysicsEngine> makeOdeEngine(SceneModelPtr model, const PhysicsConfig& config);

}  // namespace graspsim
