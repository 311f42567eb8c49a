// Synchronous velocity ramps: trapezoidal profiles in which every joint of a move starts and
// arrives at the same instant. All joints share one normalised profile s(t) in [0, 1],
// q_i(t) = q0_i + (q1_i - q0_i) s(t), whose speed and acceleration are limited so that no joint
// exceeds its own limits: the slowest joint sets the pace, the others are slowed to match.
#pragma once

#include "core/common/error.h"
#include "core/common/math.h"

namespace graspsim {

class SynchronousRamp {
 public:
  SynchronousRamp() = default;
  // q0, q1: start and goal; vmax, amax: per-joint limits (> 0).
  SynchronousRamp(const VecX& q0, const VecX& q1, const VecX& vmax, const VecX& amax);

  double duration() const { return duration_; }
  // Position and velocity at time t since the start (clamped to [0, duration]).
  void sample(double t, VecX& q, VecX& qd) const;
  const VecX& goal() const { return q1_; }

 private:
  double s(double t) const;
  double sdot(double t) const;

  VecX q0_, q1_;
  double v_ = 0, a_ = 0;       // profile speed and acceleration (of s)
  double t_acc_ = 0, duration_ = 0;
};

}  // namespace graspsim
