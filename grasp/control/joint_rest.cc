#include "grasp/control/joint_rest.h"

#include <cmath>

namespace graspsim {

JointRest::JointRest(std::vector<int> joints, double stopped_speed, double stopped_time)
    : joints_(std::move(joints)), band_(stopped_speed * stopped_time), stopped_time_(stopped_time) {}

void JointRest::reset() {
  anchor_.clear();
  held_ = 0;
}

bool JointRest::update(const SimState& state, double dt) {
  bool within = anchor_.size() == joints_.size();
  for (size_t k = 0; within && k < joints_.size(); ++k) within = std::abs(state.q[joints_[k]] - anchor_[k]) <= band_;
  if (!within) {
    // A joint left the band (or no stretch yet): a new stretch starts here.
    anchor_.resize(joints_.size());
    for (size_t k = 0; k < joints_.size(); ++k) anchor_[k] = state.q[joints_[k]];
    held_ = 0;
    return false;
  }
  held_ += dt;
  return held_ >= stopped_time_ - 1e-9;
}

}  // namespace graspsim
