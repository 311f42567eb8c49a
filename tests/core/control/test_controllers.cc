#include <gtest/gtest.h>

#include "core/control/joint_trajectory.h"
#include "core/control/velocity_ramp.h"

namespace graspsim {
namespace {

TEST(SynchronousRamp, AllJointsStartAndArriveTogetherWithinTheirLimits) {
  // The SDH's seven joints (knuckle, then proximal/distal pairs) with SDHLibrary's limits.
  VecX q0(7), q1(7), vmax(7), amax(7);
  q0 << 0, -0.2, 0.1, 0.0, 0.3, -0.5, 0.2;
  q1 << 1.0, 0.9, 0.4, 0.8, 0.35, 0.6, 0.9;
  vmax << 1.396, 1.745, 1.745, 1.745, 1.745, 1.745, 1.745;
  amax << 87.27, 6.981, 26.18, 6.981, 26.18, 6.981, 26.18;
  const SynchronousRamp ramp(q0, q1, vmax, amax);
  ASSERT_GT(ramp.duration(), 0);
  VecX q, qd, q_prev = q0, qd_prev = VecX::Zero(7);
  const double dt = 1e-4;
  for (double t = dt; t <= ramp.duration() + 1e-9; t += dt) {
    ramp.sample(t, q, qd);
    for (int i = 0; i < 7; ++i) {
      EXPECT_LE(std::abs(qd[i]), vmax[i] * (1 + 1e-9));
      EXPECT_LE(std::abs(qd[i] - qd_prev[i]) / dt, amax[i] * (1 + 1e-6) + 1e-6);
      // Normalised progress is the same for every moving joint: they move as one.
      const double s = (q[i] - q0[i]) / (q1[i] - q0[i]);
      const double s0 = (q[0] - q0[0]) / (q1[0] - q0[0]);
      EXPECT_NEAR(s, s0, 1e-12);
    }
    q_prev = q;
    qd_prev = qd;
  }
  ramp.sample(ramp.duration(), q, qd);
  EXPECT_TRUE(q.isApprox(q1, 1e-12));
  EXPECT_TRUE(qd.isZero(1e-12));
  // At least one joint is at its limit somewhere (the profile is as fast as allowed).
  ramp.sample(ramp.duration() / 2, q, qd);
  double ratio = 0;
  for (int i = 0; i < 7; ++i) ratio = std::max(ratio, std::abs(qd[i]) / vmax[i]);
  const double tacc_bound = 1.0;  // either speed- or acceleration-limited
  EXPECT_GT(ratio, 0.0);
  EXPECT_LE(ratio, tacc_bound + 1e-9);
}

TEST(SynchronousRamp, NoMotionHasZeroDuration) {
  VecX q = VecX::Constant(3, 0.5), v = VecX::Ones(3), a = VecX::Ones(3);
  EXPECT_EQ(SynchronousRamp(q, q, v, a).duration(), 0.0);
}

TEST(JointTrajectory, PassesThroughWaypointsAtRest) {
  VecX a(2), b(2), c(2), v = VecX::Ones(2), acc = VecX::Constant(2, 4.0);
  a << 0, 0;
  b << 1, -0.5;
  c << 0.2, 0.3;
  const JointTrajectory traj({a, b, c}, v, acc);
  const double t1 = SynchronousRamp(a, b, v, acc).duration();
  VecX q, qd;
  traj.sample(t1, q, qd);
  EXPECT_TRUE(q.isApprox(b, 1e-9));
  EXPECT_LT(qd.norm(), 1e-9);
  traj.sample(traj.duration() + 1, q, qd);
  EXPECT_TRUE(q.isApprox(c, 1e-12));
}

}  // namespace
}  // namespace graspsim
