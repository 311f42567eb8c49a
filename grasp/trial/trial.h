// One grasp trial, the protocol of method.md "Evaluation": robot at home -> camera image ->
// contour -> plan -> robot to the start of the approach -> simulate the approach (arm kinematic
// along its path) -> close with online tactile control until the finger joints stop -> lift
// (10 cm at 5 cm/s), hold 1 s -> evaluate outcome and grasp quality.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/physics/physics_config.h"
#include "core/sim/recording.h"
#include "grasp/control/tactile_grasp_controller.h"
#include "grasp/planning/approach_planner.h"
#include "grasp/quality/wrench_space.h"
#include "grasp/trial/object_scene.h"

namespace graspsim {

// The seed's two control cases (method.md Step 2.4); any (b1, b2, b3) is accepted besides.
TactileControlParams controlCase(int case_id);

struct TrialConfig {
  ObjectSource object;
  int support = 0;                   // support mode index (0 = most probable)
  int case_id = 1;                   // 1 or 2 set b1 b2 b3; 0 = use `control` as given
  TactileControlParams control = controlCase(1);
  std::string engine = "bullet";
  uint64_t seed = 1;
  PlannerConfig planner;
  PhysicsConfig physics;
  double control_period = 0.001;     // [s]
  double approach_speed = 0.5;       // fraction of the arm's joint speed limits on the approach path
  double lift_height = 0.10;         // [m]
  double lift_speed = 0.05;          // [m/s]
  double hold_time = 1.0;            // [s]
  double slip_threshold = 0.02;      // [m] object motion in the hand beyond this: object_slipped
  double record_rate = 100;          // [Hz] recording frames per simulated second
  double wall_timeout = 600;         // [s] wall-clock limit of the simulation: "timeout"
  bool write_report = true;
  // Called with every recorded frame (and the trial id) as the trial runs, e.g. to stream it to a
  // viewer; it runs on the trial's thread and must be cheap. Not part of the result.
  std::function<void(const std::string& trial_id, const RecordedFrame& frame)> on_frame;
  std::string id;                    // trial id (file names, results); default from the config
  std::string defaultId() const;
  // Cases 1 and 2 set the objective weights b1 b2 b3 of `control` (its other fields stay).
  void applyCase();
  void validate() const;
};

struct TrialQuality {
  bool valid = false;
  grasp::GraspQuality q;
  int contacts = 0;
};

struct TrialResult {
  std::string id;
  std::string outcome = "crashed";  // DESIGN.md taxonomy
  std::string detail;
  double f2d = 0;
  TrialQuality before_lift, after_hold;
  double slip = 0;                 // [m] object displacement in the palm frame over lift and hold
  double lift_achieved = 0;        // [m] how far the object rose
  double first_touch = -1, grasp_done = -1, lift_start = -1, end_time = 0;  // [s] simulated
  double wall_seconds = 0;
  std::string engine;
  uint64_t seed = 0;
  TactileControlParams control;  // as used: the case's weights applied (the config may not have them yet)
  nlohmann::json toJson(const TrialConfig& config) const;
};

// Runs the trial, writing into out_dir (created): result.json, plan.json, camera.png, recording.gsrec
// and report.png. Never throws for simulation problems (they are outcomes); throws InputError for a
// bad config or object.
TrialResult runTrial(const TrialConfig& config, const std::string& asset_dir, const std::string& out_dir);

}  // namespace graspsim
