#include "core/control/joint_trajectory.h"

namespace graspsim {

JointTrajectory::JointTrajectory(const std::vector<VecX>& waypoints, const VecX& vmax, const VecX& amax,
                                 double speed_scale) {
  GRASPSIM_CHECK(!waypoints.empty(), "a trajectory needs at least one waypoint");
  GRASPSIM_CHECK(speed_scale > 0 && speed_scale <= 1, "speed_scale in (0, 1]");
  last_ = waypoints.back();
  for (size_t i = 1; i < waypoints.size(); ++i) {
    segments_.emplace_back(waypoints[i - 1], waypoints[i], vmax * speed_scale, amax * speed_scale * speed_scale);
    starts_.push_back(duration_);
    duration_ += segments_.back().duration();
  }
  if (segments_.empty()) segments_.emplace_back(waypoints[0], waypoints[0], vmax, amax), starts_.push_back(0);
}

void JointTrajectory::sample(double t, VecX& q, VecX& qd) const {
  if (t >= duration_) {
    q = last_;
    qd = VecX::Zero(last_.size());
    return;
  }
  size_t i = 0;
  while (i + 1 < segments_.size() && t >= starts_[i + 1]) ++i;
  segments_[i].sample(t - starts_[i], q, qd);
}

}  // namespace graspsim
