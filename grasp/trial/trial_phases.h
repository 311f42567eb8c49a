// The trial protocol as the method's phases (docs/method.md "Evaluation"), each a function with
// explicit inputs and outputs: perceive, plan, place, then the dynamic phases approach, close,
// lift and hold on one TrialSimulation, and evaluate. runTrial (trial.cc) strings them together.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/collision/collision_world.h"
#include "core/sim/stepping_loop.h"
#include "grasp/control/grasp_controller.h"
#include "grasp/control/sim_robot.h"
#include "grasp/planning/approach_planner.h"
#include "grasp/planning/hand_model.h"
#include "grasp/results/trial_result.h"
#include "grasp/trial/perception.h"
#include "grasp/trial/support_modes.h"
#include "grasp/trial/trial_config.h"

namespace graspsim {

// Why a phase ended the trial early: the outcome to record and a line for the person reading it.
struct TrialStop {
  Outcome outcome;
  std::string detail;
};

// What stays fixed for the whole trial: the scene with the object, its support pose, the robot.
struct TrialSetup {
  ObjectScene scene;
  SupportMode mode;   // the object's pose on the table: its stored support mode (the same for every engine), then placed
  ObjectPlacement placement;  // where it was placed (docs/placements.md)
  int object = -1;    // the object's body
  int arm = -1;       // the arm's device
  HandModel hand;
  BodySet hand_set;   // the hand's bodies (contacts with them are grasp contacts)
  double rho = 0;     // [m] torque scale of the grasp quality: the object's largest COM-to-surface distance
  PlannerConfig planner;  // the trial's planner config, blind heights resolved from the database
};

// The scene for cfg.object, with scene.xml written into out_dir, and the chosen support mode at
// the config's placement (given, or drawn per seed). Throws InputError for an unknown object, a
// support index that is not one of its distinct modes, or a placement that fails its checks.
TrialSetup setupTrial(const TrialConfig& cfg, const std::string& asset_dir, const std::string& out_dir);

// The robot at home (arm out of view, hand open in the parallel pre-shape), the object in its pose.
SimState homeState(const TrialSetup& setup, const TrialConfig& cfg);

// Perceive: the overhead camera image (written as camera.png) and the object's blob.
Perception perceivePhase(const TrialSetup& setup, const SimState& home, const std::string& out_dir);

// Plan: the approach from the blob (written as plan.json, with the blob's outline).
PlanResult planPhase(const TrialSetup& setup, const TrialConfig& cfg, const Perception& seen, const std::string& out_dir);
// The stop for a plan that found no approach.
TrialStop noApproachStop(const PlanResult& plan);

// Place: the robot at the start of the approach path (arm above the object, hand in the planned
// pre-shape). `path` is the rest of the arm's path, from that start down to grasp height.
struct Placement {
  SimState start;
  std::vector<VecX> path;
  bool hand_touches_object = false;  // then the trial is collision_initially
};
Placement placePhase(const TrialSetup& setup, const TrialConfig& cfg, const PlanResult& plan, const SimState& home);

// The dynamic part of a trial: simulator, tactile arrays, PD control of the hand, the robot
// interfaces over them (the phases command the arm and run the grasp controller through these
// only), the recording (recording.gsrec with the controller's stream, and cfg.on_frame) and the
// events seen while stepping.
class TrialSimulation {
 public:
  // wall_start [s, steady clock]: when the trial began; cfg.wall_timeout counts from it.
  TrialSimulation(const TrialSetup& setup, const TrialConfig& cfg, const SimState& start, const std::string& trial_id,
                  const std::string& out_dir, double wall_start);

  // Steps for `duration` [s] (or until done()); false when the simulation failed or ran out of
  // wall-clock time: stop() then says which.
  bool run(double duration, const SteppingLoop::Control& control, const SteppingLoop::Check& done = {});
  TrialStop stop() const;

  Simulator& sim() { return sim_; }
  const Simulator& sim() const { return sim_; }
  HandInterface& hand() { return hand_; }
  ArmInterface& arm() { return arm_; }
  const ArmInterface& arm() const { return arm_; }
  const TactileInterface& tactile() const { return tactile_io_; }
  const SensorSampler& sensors() const { return sensors_; }
  double controlPeriod() const { return loop_.controlPeriod(); }  // [s] as rounded to steps
  // The next `steps` steps of run() move the robot without the physics (SteppingLoop::skipDynamicsFor).
  void skipDynamicsFor(long steps) { loop_.skipDynamicsFor(steps); }
  double firstTouch() const { return first_touch_; }             // [s], -1 before any touch
  bool handTouchesObject() const;
  // The grasp controller started, or run for one control period, on the hand and pads; both go
  // into the recording's control stream (what it read, what it commanded).
  void startController(GraspController& controller);
  void updateController(GraspController& controller);
  // Writes a last frame when control samples are waiting for one (call when the run is over).
  void finishRecording();
  // With cfg.write_report, the recording as written (header and frames), kept in memory for the
  // report (RecordingWriter::keepCopy); nothing otherwise. Moved out: call once, after finishRecording().
  std::optional<Recording> takeRecording() { return recording_.takeCopy(); }

 private:
  void record();
  void logControl(int kind);
  ControlStreamHeader controlStreamHeader() const;

  const TrialSetup& setup_;
  const TrialConfig& cfg_;
  std::string trial_id_;
  Simulator sim_;
  TactileSystem tactile_;
  SensorSampler sensors_;  // the scene's range and switch sensors (none in the bundled trial scenes)
  PdController pd_;
  SteppingLoop loop_;
  SimHand hand_;
  SimArm arm_;
  SimTactile tactile_io_;
  std::vector<int> commanded_;  // the hand's actuated joints (the control stream's targets)
  ControlSamples control_log_;  // control samples not yet in a recorded frame
  RecordingWriter recording_;
  double wall_start_;           // [s] steady clock when the trial began
  double first_touch_ = -1;     // [s]
  LoopEnd last_end_ = LoopEnd::Elapsed;
};

// Approach: the arm follows `path` down to grasp height; the hand holds its pre-shape. With
// cfg.free_space_kinematic the part before the robot nears anything it could touch
// (freeSpaceSteps) is moved without the physics, the object resting at its support pose.
bool approachPhase(TrialSimulation& ts, const TrialSetup& setup, const TrialConfig& cfg, const std::vector<VecX>& path);

// Close: the tactile grasp controller closes the hand until the finger joints stop (or it times
// out). The controller is returned running: lift and hold keep it gripping.
bool closePhase(TrialSimulation& ts, GraspController& controller, const TrialConfig& cfg);

// Lift: the flange straight up by cfg.lift_height at cfg.lift_speed along IK waypoints.
struct LiftPath {
  std::vector<VecX> waypoints;  // arm configurations, the current one first; fewer than
                                // pieces + 1 when IK failed on the way up
  int pieces = 1;               // waypoints planned above the first
  double height = 0;            // [m] planned rise of the flange (cfg.lift_height)
  double piece_time = 0;        // [s] between waypoints
};
LiftPath planLift(const TrialSimulation& ts, const TrialSetup& setup, const TrialConfig& cfg);
// [m] how far the IK lets the flange rise along the lift.
double reachableLift(const LiftPath& lift);
// The stop for a lift the arm cannot make: IK reaches less than half the planned rise (on the first
// waypoint: none at all), so the trial cannot test whether the grasp holds the object up
// (lift_unreachable); nothing when the lift can go ahead.
std::optional<TrialStop> liftUnreachableStop(const LiftPath& lift);
bool liftPhase(TrialSimulation& ts, GraspController& controller, const LiftPath& lift);

// Hold: the arm stays at the top of the lift for cfg.hold_time while the controller grips.
bool holdPhase(TrialSimulation& ts, GraspController& controller, const LiftPath& lift, const TrialConfig& cfg);

// [s] on the steady clock, for wall-clock limits and timings.
double wallClockNow();

// Grasp quality of the hand-object contacts now (docs/quality.md).
QualityRecord graspQualityNow(const TrialSimulation& ts, const TrialSetup& setup);

// Evaluate: slip and lift of the object against its pose in the palm when the lift began, and the
// outcome (success, object_slipped or object_dropped).
struct ObjectInPalm {
  Pose X_PO;       // object pose in the palm frame
  double z = 0;    // [m] object height in the world
};
ObjectInPalm objectInPalm(const TrialSimulation& ts, const TrialSetup& setup);
TrialStop evaluatePhase(const TrialSimulation& ts, const TrialSetup& setup, const TrialConfig& cfg,
                        const ObjectInPalm& before_lift, const LiftPath& lift, TrialResult& result);

}  // namespace graspsim
