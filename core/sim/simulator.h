// The stepping loop above the engine: joint efforts become body wrenches, kinematic joints and
// poses become kinematic body targets, the engine steps, and the SimState (joint positions and
// velocities, floating poses, contacts) is read back. Blow-ups are detected here, once, for every
// engine.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/physics/articulation.h"
#include "core/physics/physics_engine.h"

namespace graspsim {

// Why a simulation was stopped: it produced NaN/Inf, a body moved impossibly fast, or bodies
// interpenetrated beyond the configured bound.
struct SimulationFailure {
  std::string kind;   // "non_finite", "speed", "penetration"
  int body = -1;      // the offending body
  long step = 0;      // step index at which it was detected
  double time = 0;    // [s]
  std::string message;  // for the user: names the body, the step and the value
};

class Simulator {
 public:
  Simulator(SceneModelPtr model, const PhysicsConfig& config);
  Simulator(SceneModelPtr model, const PhysicsConfig& config, const SimState& initial);

  const SceneModel& model() const { return *model_; }
  const SimState& state() const { return state_; }
  const PhysicsConfig& config() const { return config_; }
  const PhysicsEngine& engine() const { return *engine_; }
  double time() const { return state_.time; }
  long stepCount() const { return steps_; }
  double dt() const { return config_.dt; }

  // Efforts applied at the joints with rigid children during the next steps (njoint) [N m | N].
  // Joint damping from the model is added on top. Kept until changed.
  VecX& jointEfforts() { return tau_cmd_; }
  // Command a joint whose child is kinematic (an arm joint): position at the end of the next step
  // and velocity. Kept until changed.
  void commandKinematicJoint(int joint, double q, double qd = 0);
  // Command a floating kinematic frame's pose and velocity for the end of the next step.
  void commandKinematicPose(int frame, const Pose& X_WF, const Twist& V = {});
  // An extra wrench on a rigid body for the next step only (world frame, at its centre of mass).
  void addBodyWrench(int body, const Vec3& force_W, const Vec3& torque_W = Vec3::Zero());
  // Overwrite one body's engine state (for tests and perturbations); takes effect immediately.
  void setBodyState(int body, const BodyState& s);

  // Advances one physics step. Returns false (and sets failure()) if the simulation blew up;
  // after a failure, further steps do nothing.
  bool step();
  // Advances one step of simulated time without the engine, for the part of a motion where
  // nothing can touch (the caller's to know, e.g. from a distance query): kinematic joints and
  // poses take their commands, every other joint keeps its position at zero velocity, floating
  // rigid bodies stay where they are, at rest, and there are no contacts. The engine's bodies are
  // moved there before the next step(). Time and step count advance as step() advances them, so
  // what follows runs on the same clock. False (doing nothing) after a failure.
  bool stepWithoutDynamics();
  const std::optional<SimulationFailure>& failure() const { return failure_; }

  const ContactList& contacts() const { return contacts_; }
  // Engine poses and velocities of every body after the last step (the true body states; state()
  // holds the joint coordinates derived from them).
  const std::vector<BodyState>& bodyStates() const { return bodies_; }

 private:
  void init(const SimState& initial);
  void prepareInput();
  void readBack();
  void checkFailure();
  void fail(const std::string& kind, int body, const std::string& message);

  SceneModelPtr model_;
  PhysicsConfig config_;
  std::unique_ptr<PhysicsEngine> engine_;
  Articulation articulation_;
  SimState state_;
  VecX tau_cmd_;
  VecX kin_q_, kin_qd_;                 // (njoint) commands for kinematic joints
  std::vector<Pose> kin_pose_;          // (nfloating) commands for floating kinematic frames
  std::vector<Twist> kin_twist_;
  std::vector<char> joint_is_kinematic_;  // (njoint) child body is kinematic
  StepInput input_;
  std::vector<int> kinematic_frames_;  // frames that place the kinematic bodies (framesAbove)
  SimState next_;                      // scratch of prepareInput(): the commanded state of the step's end
  std::vector<Twist> next_V_;          // (nframe) scratch: its frame velocities (kinematic_frames_ only)
  std::vector<BodyState> bodies_;
  ContactList contacts_;
  std::optional<SimulationFailure> failure_;
  long steps_ = 0;
  bool engine_behind_ = false;  // stepWithoutDynamics moved bodies_ but not yet the engine's bodies
};

}  // namespace graspsim
