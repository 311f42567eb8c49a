// The one narrow interface between graspsim and a physics engine. An engine holds rigid and
// kinematic bodies and the joint constraints between them; everything else (controllers, joint
// torques, sensors, failure checks) is computed above it, once, by core/sim.
//
// Public methods check their arguments and call the private Do...() virtuals (Drake's pattern),
// so every backend gets the same checks. Backends are separate libraries in core/physics/<engine>/
// that register themselves (engine_registry.h); nothing outside those folders includes an engine
// header (the benchmark baselines in bench/baselines/ aside).
//
// BACKEND AUTHORS: core/physics/README.md is the full contract (semantics of bodies, joints,
// contacts, forces, determinism, registration, build) that every backend must implement.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/physics/contact.h"
#include "core/physics/physics_config.h"
#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim {

// Pose and velocity of a body's frame (not its centre of mass) in the world.
struct BodyState {
  Pose X_WB = Pose::Identity();
  Twist V_WB;  // linear velocity of the body frame's origin, angular velocity, both in world axes
};

// What a step applies: a wrench per rigid body (joint torques, damping, user forces; gravity is
// the engine's), and where each kinematic body must be at the end of the step.
struct StepInput {
  std::vector<Vec3> force_W;   // (nbody) force at the body's centre of mass [N]; ignored for non-rigid
  std::vector<Vec3> torque_W;  // (nbody) torque [N m]
  std::vector<BodyState> kinematic_target;  // (nbody) pose at the end of the step and velocity over it;
                                            // used for kinematic bodies only
  void resize(size_t nbody);
  void clearWrenches();
};

struct EngineCapabilities {
  bool joint_limits = true;           // joint limits enforced as constraints
  bool kinematic_bodies = true;
  bool contact_forces = true;         // contacts report normal and friction forces
  bool deterministic = true;          // bit-identical replays from the same inputs
};

class PhysicsEngine {
 public:
  virtual ~PhysicsEngine() = default;
  PhysicsEngine(const PhysicsEngine&) = delete;
  PhysicsEngine& operator=(const PhysicsEngine&) = delete;

  const std::string& name() const { return name_; }
  const SceneModel& model() const { return *model_; }
  const PhysicsConfig& config() const { return config_; }

  // Teleports every body (rigid and kinematic) to the given states, (nbody).
  void setBodyStates(const std::vector<BodyState>& states);
  // Reads every body's state, (nbody).
  void getBodyStates(std::vector<BodyState>& states) const;
  // Advances by config().dt.
  void step(const StepInput& input);
  // Contacts of the last step, with the forces the solver applied.
  void getContacts(ContactList& contacts) const;
  EngineCapabilities capabilities() const { return DoCapabilities(); }

 protected:
  PhysicsEngine(std::string name, SceneModelPtr model, PhysicsConfig config);

 private:
  virtual void DoSetBodyStates(const std::vector<BodyState>& states) = 0;
  virtual void DoGetBodyStates(std::vector<BodyState>& states) const = 0;
  virtual void DoStep(const StepInput& input) = 0;
  virtual void DoGetContacts(ContactList& contacts) const = 0;
  virtual EngineCapabilities DoCapabilities() const = 0;

  std::string name_;
  SceneModelPtr model_;
  PhysicsConfig config_;
};

// Engines linked into this program, in alphabetical order, e.g. {"bullet", "ode"}; empty when
// none is (a build without engines, or a program that does not link graspsim_engines).
std::vector<std::string> availableEngines();
// Throws InputError naming the engine and the available ones when `config.engine` is unknown.
std::unique_ptr<PhysicsEngine> createPhysicsEngine(SceneModelPtr model, const PhysicsConfig& config);

// Body states of every body from a SimState (forward kinematics must be current).
std::vector<BodyState> bodyStatesFromState(const SceneModel& model, const SimState& state);

}  // namespace graspsim
