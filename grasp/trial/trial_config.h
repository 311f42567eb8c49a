// What one trial is asked to do: the object, support mode, control case, engine, seed, and the
// protocol's timings and thresholds (docs/method.md "Evaluation").
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "core/physics/physics_config.h"
#include "core/sim/recording.h"
#include "grasp/control/tactile_grasp_controller.h"
#include "grasp/planning/approach_planner.h"
#include "grasp/trial/object_scene.h"
#include "grasp/trial/placement.h"

namespace graspsim {

// The seed's two control cases (docs/method.md, step 2.4); any (b1, b2, b3) is accepted besides.
TactileControlParams controlCase(int case_id);

// A trial's physics step: 1 ms, the control period, twice the library's 0.5 ms. Chosen by
// measurement (docs/performance.md, "The trial's physics step and the closing phase"): on the
// default campaign the trials' summed wall time fell by 30 % on ODE (339 -> 239 s) and the CPU by
// 47 % on Bullet, with 111, 110 and 111 of 112 outcomes unchanged on ODE, Bullet and MuJoCo.
inline constexpr double kTrialDt = 0.001;  // [s]
// A trial's constraint-solver iterations per step: 40, not the library's 50. Chosen by
// measurement against a 200-iteration reference (docs/performance.md, "Solver iterations against
// a converged reference"): on the default campaign 40 iterations agree with it in about as many
// outcomes as 50 do (ODE 110 against 109 of 112, Bullet 107 against 108), the trials that differ
// are the same few marginal grasps at every count, and ODE's contact phases cost 16 % less.
inline constexpr int kTrialSolverIterations = 40;
PhysicsConfig trialPhysics();

struct TrialConfig {
  ObjectSource object;
  int support = 0;                   // support mode index (0 = most probable)
  // Where the object stands (docs/placements.md): x, y and yaw as given, or, with `sampling`,
  // placement number `placement.index` drawn from its region for this seed.
  ObjectPlacement placement;
  std::optional<PlacementSampling> sampling;
  int case_id = 1;                   // 1 or 2 set b1 b2 b3; 0 = use `control` as given
  TactileControlParams control = controlCase(1);
  std::string engine = "bullet";
  uint64_t seed = 1;
  PlannerConfig planner;
  PhysicsConfig physics = trialPhysics();  // the engine is set from `engine` when the trial runs
  double control_period = 0.001;     // [s]
  double approach_speed = 0.5;       // fraction of the arm's joint speed limits on the approach path
  // The approach's free-space part (until the robot nears anything it could touch) moved
  // kinematically, without stepping the physics (grasp/trial/free_space.h; docs/method.md).
  bool free_space_kinematic = true;
  double lift_height = 0.10;         // [m]
  double lift_speed = 0.05;          // [m/s]
  double hold_time = 1.0;            // [s]
  double slip_threshold = 0.02;      // [m] object motion in the hand beyond this: object_slipped
  double record_rate = 100;          // [Hz] recording frames per simulated second
  double wall_timeout = 600;         // [s] wall-clock limit of the simulation: "timeout"
  bool write_report = true;
  // DIR/recording.gsrec (~7 MB per database trial at the default rate). Off, the report still gets
  // its 3D snapshots and curves from the recording kept in memory; replay and the viewer's 3D
  // playback need the file.
  bool write_recording = true;
  // Called with every recorded frame (and the trial id) as the trial runs, e.g. to stream it to a
  // viewer; it runs on the trial's thread and must be cheap. Not part of the result.
  std::function<void(const std::string& trial_id, const RecordedFrame& frame)> on_frame;
  // Called with each note or warning about a --mesh object (its repair, where its inertia comes
  // from, its size against the hand's span: grasp/trial/object_fit.h) before the trial runs.
  std::function<void(const std::string& line)> on_note;
  std::string id;                    // trial id (file names, results); default from the config
  std::string defaultId() const;
  // Cases 1 and 2 set the objective weights b1 b2 b3 of `control` (its other fields stay).
  void applyCase();
  void validate() const;
};

}  // namespace graspsim
