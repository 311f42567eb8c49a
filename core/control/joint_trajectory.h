// A joint-space path through waypoints, each segment a synchronous ramp that starts and ends at
// rest: what the arm follows from home to the approach start and down to grasp height.
#pragma once

#include <vector>

#include "core/control/velocity_ramp.h"

namespace graspsim {

class JointTrajectory {
 public:
  JointTrajectory() = default;
  // waypoints[0] is the start. vmax/amax per joint; speed_scale in (0, 1] slows the whole path.
  JointTrajectory(const std::vector<VecX>& waypoints, const VecX& vmax, const VecX& amax, double speed_scale = 1.0);

  double duration() const { return duration_; }
  void sample(double t, VecX& q, VecX& qd) const;
  bool empty() const { return segments_.empty(); }

 private:
  std::vector<SynchronousRamp> segments_;
  std::vector<double> starts_;  // start time of each segment
  double duration_ = 0;
  VecX last_;
};

}  // namespace graspsim
