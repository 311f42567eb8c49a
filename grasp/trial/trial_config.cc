#include "grasp/trial/trial_config.h"

#include <cctype>
#include <cmath>
#include <sstream>

#include "core/common/error.h"

namespace graspsim {

TactileControlParams controlCase(int case_id) {
  TactileControlParams p;
  if (case_id == 2) p.b2 = 1.0;  // case 2: b1 = 0, b2 = 1 (minimise the tactile net torque)
  return p;                      // case 1: b1 = b2 = 0, keep closing; tactile data unused
}

PhysicsConfig trialPhysics() {
  PhysicsConfig p;
  p.dt = kTrialDt;
  p.solver_iterations = kTrialSolverIterations;
  return p;
}

void TrialConfig::applyCase() {
  if (case_id <= 0) return;  // case 0: the weights are given
  const TactileControlParams weights = controlCase(case_id);
  control.b1 = weights.b1;
  control.b2 = weights.b2;
  control.b3 = weights.b3;
}

std::string TrialConfig::defaultId() const {
  std::ostringstream out;
  out << object.label() << "_s" << support << "_c" << case_id;
  if (sampling && sampling->count > 1) out << "_p" << placement.index;  // one of several placements
  out << "_" << engine << "_seed" << seed;
  // Ids name folders and URLs: anything but [A-Za-z0-9_.-] (from a mesh file's name, say) becomes _.
  std::string id = out.str();
  for (char& ch : id)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.')) ch = '_';
  if (!id.empty() && id[0] == '.') id[0] = '_';
  return id;
}

void TrialConfig::validate() const {
  auto bad = [](const std::string& f, const std::string& what) { throw InputError(SourceLoc{"trial config", 0}, "'" + f + "' " + what); };
  if (support < 0) bad("support", "must be >= 0");
  if (case_id < 0 || case_id > 2) bad("case", "must be 1 or 2 (or 0 with explicit b1 b2 b3)");
  for (auto [v, f] : {std::pair{control_period, "control_period"}, {approach_speed, "approach_speed"}, {lift_height, "lift_height"},
                      {lift_speed, "lift_speed"}, {slip_threshold, "slip_threshold"}, {record_rate, "record_rate"},
                      {wall_timeout, "wall_timeout"}})
    if (!std::isfinite(v) || v <= 0) bad(f, "must be a finite number > 0");
  if (!std::isfinite(hold_time) || hold_time < 0) bad("hold_time", "must be >= 0");
  if (approach_speed > 1) bad("approach_speed", "must be in (0, 1]");
  for (auto [v, f] : {std::pair{placement.x, "x"}, {placement.y, "y"}, {placement.yaw, "yaw"}})
    if (!std::isfinite(v)) bad(f, "must be a finite number");
  if (sampling) {
    sampling->validate();
    if (placement.index < 0 || placement.index >= sampling->count) bad("placement", "index must be below the placement count");
  }
  physics.validate();
  planner.validate();
  control.validate();
  if (control_period < physics.dt) bad("control_period", "must be >= the physics dt");
}

}  // namespace graspsim
