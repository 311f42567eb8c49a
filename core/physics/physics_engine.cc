#include "core/physics/physics_engine.h"

#include <cmath>

#include "core/physics/engine_registry.h"

namespace graspsim {

void StepInput::resize(size_t nbody) {
  force_W.assign(nbody, Vec3::Zero());
  torque_W.assign(nbody, Vec3::Zero());
  kinematic_target.resize(nbody);
}

void StepInput::clearWrenches() {
  for (auto& f : force_W) f.setZero();
  for (auto& t : torque_W) t.setZero();
}

PhysicsEngine::PhysicsEngine(std::string name, SceneModelPtr model, PhysicsConfig config)
    : name_(std::move(name)), model_(std::move(model)), config_(std::move(config)) {
  GRASPSIM_CHECK(model_ != nullptr, "engine needs a model");
}

void PhysicsEngine::setBodyStates(const std::vector<BodyState>& states) {
  GRASPSIM_CHECK(states.size() == model_->bodies.size(), "one state per body");
  DoSetBodyStates(states);
}

void PhysicsEngine::getBodyStates(std::vector<BodyState>& states) const {
  states.resize(model_->bodies.size());
  DoGetBodyStates(states);
}

void PhysicsEngine::step(const StepInput& input) {
  const size_t n = model_->bodies.size();
  GRASPSIM_CHECK(input.force_W.size() == n && input.torque_W.size() == n && input.kinematic_target.size() == n,
                 "step input must have one entry per body");
  DoStep(input);
}

void PhysicsEngine::getContacts(ContactList& contacts) const {
  contacts.clear();
  DoGetContacts(contacts);
}

void PhysicsConfig::validate() const {
  auto bad = [](const std::string& field, const std::string& what) {
    throw InputError(SourceLoc{"physics config", 0}, "'" + field + "' " + what);
  };
  auto positive = [&](double v, const char* field) {
    if (!std::isfinite(v) || v <= 0) bad(field, "must be a finite number > 0");
  };
  positive(dt, "dt");
  if (dt > 0.01) bad("dt", "must be <= 0.01 s (contacts and 1 ms control need small steps)");
  if (solver_iterations < 1 || solver_iterations > 10000) bad("solver_iterations", "must be in 1..10000");
  positive(contact.stiffness, "contact.stiffness");
  if (!std::isfinite(contact.damping_ratio) || contact.damping_ratio < 0) bad("contact.damping_ratio", "must be >= 0");
  if (!std::isfinite(contact.margin) || contact.margin < 0 || contact.margin > 0.05) bad("contact.margin", "must be in [0, 0.05] m");
  if (!std::isfinite(contact.restitution_threshold) || contact.restitution_threshold < 0)
    bad("contact.restitution_threshold", "must be >= 0");
  if (contact.max_contacts_per_pair < 1 || contact.max_contacts_per_pair > 64)
    bad("contact.max_contacts_per_pair", "must be in 1..64");
  positive(failure.max_linear_speed, "failure.max_linear_speed");
  positive(failure.max_angular_speed, "failure.max_angular_speed");
  positive(failure.max_penetration, "failure.max_penetration");
}

std::vector<std::string> availableEngines() { return registeredEngines(); }

std::unique_ptr<PhysicsEngine> createPhysicsEngine(SceneModelPtr model, const PhysicsConfig& config) {
  config.validate();
  if (const EngineFactory create = findEngine(config.engine)) return create(std::move(model), config);
  std::string list;
  for (const auto& n : availableEngines()) list += (list.empty() ? "" : ", ") + n;
  throw InputError(SourceLoc{"--engine", 0}, "unknown physics engine '" + config.engine + "' (available: " + list + ")");
}

}  // namespace graspsim

#include "core/kinematics/velocity.h"

namespace graspsim {

std::vector<BodyState> bodyStatesFromState(const SceneModel& model, const SimState& state) {
  const std::vector<Twist> V = frameVelocities(model, state);
  std::vector<BodyState> out(model.bodies.size());
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const int f = model.bodies[b].frame;
    out[b].X_WB = state.X_WF[f];
    out[b].V_WB = V[f];
  }
  return out;
}

}  // namespace graspsim
