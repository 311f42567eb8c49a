#include "grasp/control/tactile_control_params.h"

#include <cmath>
#include <string>
#include <utility>

#include "core/common/error.h"

namespace graspsim {

void TactileControlParams::validate() const {
  auto bad = [](const std::string& f, const std::string& what) {
    throw InputError(SourceLoc{"grasp control", 0}, "'" + f + "' " + what);
  };
  for (auto [v, f] : {std::pair{b1, "b1"}, {b2, "b2"}, {b3, "b3"}})
    if (!std::isfinite(v) || v < 0) bad(f, "must be a finite number >= 0");
  for (auto [v, f] : {std::pair{closing_speed, "closing_speed"}, {touch_force, "touch_force"}, {squeeze_lead, "squeeze_lead"},
                      {step_size, "step_size"}, {grip_effort, "grip_effort"}, {max_alpha_rate, "max_alpha_rate"}, {stopped_speed, "stopped_speed"},
                      {stopped_time, "stopped_time"}, {timeout, "timeout"}})
    if (!std::isfinite(v) || v <= 0) bad(f, "must be a finite number > 0");
  if (!std::isfinite(distal_ratio) || distal_ratio < 0 || distal_ratio > 2) bad("distal_ratio", "must be in [0, 2]");
}

}  // namespace graspsim
