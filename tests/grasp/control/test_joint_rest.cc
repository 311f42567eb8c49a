// "Until the finger joints stop", judged from positions: joints whose velocities chatter while they
// stay put are at rest; a joint that creeps faster than stopped_speed never is, slower than it is.
#include <gtest/gtest.h>

#include <cmath>

#include "grasp/control/joint_rest.h"

namespace graspsim {
namespace {

constexpr double kDt = 0.001;         // [s] the trials' control period
constexpr double kSpeed = 0.02;       // [rad/s] stopped_speed
constexpr double kStretch = 0.15;     // [s] stopped_time

SimState twoJoints() {
  SimState s;
  s.q = VecX::Zero(3);
  s.qd = VecX::Zero(3);
  return s;
}

// Steps until the detector reports rest; returns the simulated time, or -1 within `limit` seconds.
template <class Motion>
double timeToRest(JointRest& rest, Motion motion, double limit) {
  SimState s = twoJoints();
  for (int k = 0; k * kDt < limit; ++k) {
    motion(k * kDt, s);
    if (rest.update(s, kDt)) return k * kDt;
  }
  return -1;
}

TEST(JointRest, JointsThatStayPutAreAtRestWhateverTheirVelocitiesSay) {
  JointRest rest({0, 2}, kSpeed, kStretch);
  // Positions within 0.5 mrad, velocities of +-0.5 rad/s on alternate steps (contact chatter).
  const double t = timeToRest(rest, [](double time, SimState& s) {
    const double sign = std::fmod(time * 1000, 2) < 1 ? 1 : -1;
    s.q << 0.7 + 0.0005 * sign, 3.0, -0.4;
    s.qd << 0.5 * sign, 0, -0.5 * sign;
  }, 1.0);
  // The first update starts the stretch; it is whole stopped_time later.
  EXPECT_NEAR(t, kStretch, 1.5 * kDt);
}

TEST(JointRest, AJointCreepingFasterThanTheStoppedSpeedIsNeverAtRest) {
  JointRest rest({0, 2}, kSpeed, kStretch);
  const double t = timeToRest(rest, [](double time, SimState& s) {
    s.q << 0.7, 0, -0.4 + 1.2 * kSpeed * time;
    s.qd.setZero();  // a reading that claims it stands still does not matter
  }, 3.0);
  EXPECT_EQ(t, -1);
}

TEST(JointRest, AJointCreepingSlowerThanTheStoppedSpeedIsAtRest) {
  JointRest rest({0, 2}, kSpeed, kStretch);
  const double t = timeToRest(rest, [](double time, SimState& s) { s.q << 0.7, 0, -0.4 + 0.8 * kSpeed * time; }, 3.0);
  EXPECT_NEAR(t, kStretch, 1.5 * kDt);
}

TEST(JointRest, OnlyItsJointsCountAndResetStartsAFreshStretch) {
  JointRest rest({0}, kSpeed, kStretch);
  SimState s = twoJoints();
  int updates = 0;
  for (; updates < 1000 && !rest.update(s, kDt); ++updates) s.q[1] += 0.01;  // joint 1 swings, untracked
  EXPECT_EQ(updates, 150);
  rest.reset();
  EXPECT_FALSE(rest.update(s, kDt));
  // A move larger than the band (0.02 x 0.15 = 3 mrad) restarts the stretch.
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(rest.update(s, kDt));
  s.q[0] += 0.004;
  for (int k = 0; k < 150; ++k) EXPECT_FALSE(rest.update(s, kDt)) << k;  // the move, then 0.149 s
  EXPECT_TRUE(rest.update(s, kDt));
}

}  // namespace
}  // namespace graspsim
