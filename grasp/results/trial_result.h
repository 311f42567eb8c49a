// The result of one trial: what result.json holds and what every line of a campaign's
// results.jsonl holds (the same object). One typed definition; result_json.h reads and writes it,
// docs/results-format.md documents it and docs/results.schema.json checks it.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "grasp/control/tactile_control_params.h"
#include "grasp/results/outcome.h"

namespace graspsim {

// Grasp quality of the hand-object contacts at one instant (docs/quality.md).
struct QualityRecord {
  bool force_closure = false;
  double epsilon = 0;  // [1] signed distance of the origin to the 6D wrench hull's boundary (torque / rho)
  double f = 0;        // [N per N of summed normal force] distance to the force hull's boundary
  double t = 0;        // [1] the same for the torque part (torque / rho)
  double volume = 0;   // [1] 6D hull volume
  int contacts = 0;    // hand-object contact points used
  std::string note;    // why there is no force closure, in words; empty with force closure
};

// Simulated times of the trial's events [s]; -1 = never reached.
struct TrialInstants {
  double first_touch = -1;  // a hand link first touched the object
  double grasp = -1;        // the grasp controller finished closing
  double after_lift = -1;   // the lift and hold ended
};

// Wall-clock time of each phase of the trial [s] (docs/method.md "Evaluation"); 0 for a phase the
// trial did not reach. Where a trial's time goes, and the summary's table of a campaign's.
struct PhaseTimes {
  double setup = 0;     // scene with the object, support pose settled in the engine
  double perceive = 0;  // camera rendering and blob extraction
  double plan = 0;      // approach planning
  double place = 0;     // robot to the start of the approach, collision check
  double approach = 0;  // simulated approach
  double close = 0;     // simulated closing under tactile control
  double lift = 0;      // IK waypoints and simulated lift
  double hold = 0;      // simulated hold
  double evaluate = 0;  // grasp quality before the lift and after the hold, outcome
  double report = 0;    // report.png
  double total() const { return setup + perceive + plan + place + approach + close + lift + hold + evaluate + report; }
};

// The phases' names as in JSON and tables, with their fields, in protocol order.
const std::vector<std::pair<const char*, double PhaseTimes::*>>& phaseFields();

// Where the object stood on the table: its support pose (which puts its centre of mass above the
// table centre) turned by `yaw` about the vertical and moved by (x, y) (docs/placements.md).
struct ObjectPlacement {
  double x = 0, y = 0;  // [m] of the object's centre of mass on the table; (0, 0) is the table centre
  double yaw = 0;       // [rad] about the table's z axis
  int index = 0;        // which of a campaign's placements (0 = the first; a single trial: 0)
};

struct TrialResult {
  // Which trial: identity as planned.
  std::string trial;      // trial id (folder and file names, URLs)
  std::string object;     // database name, or the mesh's label
  int support = 0;        // support mode index
  int case_id = 1;        // control case: 1, 2, or 0 = the weights in `control`
  TactileControlParams control;  // the control parameters as used (the case's weights applied)
  std::string engine;     // physics engine
  uint64_t seed = 0;
  std::optional<double> friction;       // --friction override: the object's friction with everything
  std::optional<double> grip_friction;  // --grip-friction override: with the robot only
  // Where the object's mass properties are not those of its own closed surface, why and whence
  // ("shell: inertia from the convex hull: 412 boundary edges"); "": exact from its surface.
  std::string object_inertia;
  ObjectPlacement placement;            // as used (a sampled one as drawn); old results: the centre

  // How it went.
  Outcome outcome = Outcome::Crashed;
  std::string detail;     // one line for a person: why, or slip and lift
  double f2d = 0;         // [1] approach objective of the chosen approach (0: none chosen)
  double slip = 0;        // [m] object displacement in the palm frame over lift and hold
  double lift = 0;        // [m] how far the object rose
  std::optional<QualityRecord> quality_before_lift;  // at the end of closing; none if never closed
  std::optional<QualityRecord> quality;              // after the hold; none if never held
  TrialInstants instants;
  double simulated_time = 0;  // [s] simulated time when the trial ended
  double wall_seconds = 0;    // [s] wall-clock time of the whole trial
  PhaseTimes phase_seconds;   // [s] wall-clock time per phase

  bool succeeded() const { return outcome == Outcome::Success; }
};

}  // namespace graspsim
