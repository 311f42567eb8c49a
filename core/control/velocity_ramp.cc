#include "core/control/velocity_ramp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspsim {

SynchronousRamp::SynchronousRamp(const VecX& q0, const VecX& q1, const VecX& vmax, const VecX& amax)
    : q0_(q0), q1_(q1) {
  GRASPSIM_CHECK(q0.size() == q1.size() && vmax.size() == q0.size() && amax.size() == q0.size(), "ramp sizes");
  double v = std::numeric_limits<double>::infinity(), a = v;
  for (Eigen::Index i = 0; i < q0.size(); ++i) {
    const double d = std::abs(q1[i] - q0[i]);
    if (d == 0) continue;
    v = std::min(v, vmax[i] / d);
    a = std::min(a, amax[i] / d);
  }
  if (!std::isfinite(v)) return;  // nothing moves
  // Trapezoid in s over [0, 1]; a triangle if full speed is never reached.
  if (v * v / a >= 1.0) {
    t_acc_ = std::sqrt(1.0 / a);
    v = a * t_acc_;
    duration_ = 2 * t_acc_;
  } else {
    t_acc_ = v / a;
    duration_ = t_acc_ + 1.0 / v;
  }
  v_ = v;
  a_ = a;
}

double SynchronousRamp::s(double t) const {
  if (duration_ <= 0) return 1.0;
  t = std::clamp(t, 0.0, duration_);
  if (t < t_acc_) return 0.5 * a_ * t * t;
  if (t > duration_ - t_acc_) {
    const double r = duration_ - t;
    return 1.0 - 0.5 * a_ * r * r;
  }
  return 0.5 * a_ * t_acc_ * t_acc_ + v_ * (t - t_acc_);
}

double SynchronousRamp::sdot(double t) const {
  if (duration_ <= 0 || t <= 0 || t >= duration_) return 0.0;
  if (t < t_acc_) return a_ * t;
  if (t > duration_ - t_acc_) return a_ * (duration_ - t);
  return v_;
}

void SynchronousRamp::sample(double t, VecX& q, VecX& qd) const {
  const double st = s(t), sd = sdot(t);
  q = q0_ + (q1_ - q0_) * st;
  qd = (q1_ - q0_) * sd;
}

}  // namespace graspsim
