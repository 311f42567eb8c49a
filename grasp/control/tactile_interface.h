// What a grasp controller may read of the tactile pads: the latest frame of a pad, by the model's
// sensor index, with the time it was taken (TactileFrame::time) and its pressure-weighted centroid
// and outward normal in the world. The simulator's arrays (SimTactile, grasp/control/sim_robot.h),
// a recorded trial (ReplayTactile, grasp/control/replay_source.h) and a real Weiss DSA driver
// (docs/hardware-interfaces.md) implement it.
#pragma once

#include "core/sensors/tactile_array.h"

namespace graspsim {

class TactileInterface {
 public:
  virtual ~TactileInterface() = default;
  // Null when the robot has no such pad.
  virtual const TactileFrame* frame(int sensor) const = 0;
};

}  // namespace graspsim
