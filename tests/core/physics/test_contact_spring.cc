// The contact spring-damper every backend uses (core/physics/contact_spring.h): which mass the
// damping is scaled with, what the damping ratio means, and that the ERP/CFM form is the same
// spring. A one-dimensional contact (a mass resting on one point under gravity) is integrated
// with the velocity-level row a constraint solver builds from ERP/CFM.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/physics/contact_spring.h"

namespace graspsim {
namespace {

constexpr double kGravity = 9.81;  // [m/s^2]

ContactModelConfig spring(double stiffness, double damping_ratio) {
  ContactModelConfig c;
  c.stiffness = stiffness;
  c.damping_ratio = damping_ratio;
  return c;
}

TEST(ContactSpring, EffectiveMassIsTheLighterRigidBodyOrTheRigidOneAgainstAFixedBody) {
  EXPECT_EQ(effectiveContactMass(0.2, 1.5), 0.2);
  EXPECT_EQ(effectiveContactMass(1.5, 0.2), 0.2);
  EXPECT_EQ(effectiveContactMass(0.0, 0.7), 0.7);  // against a fixed or kinematic body
  EXPECT_EQ(effectiveContactMass(0.7, 0.0), 0.7);
  EXPECT_EQ(effectiveContactMass(0.0, 0.0), 0.0);
  const ContactSpring s = contactSpring(spring(2e4, 1.0), 0.0, 0.0);
  EXPECT_EQ(s.damping, 0.0);  // nothing moves: no damping, and no NaN
}

TEST(ContactSpring, DampingRatioIsCAgainstTheCriticalDampingOfTheEffectiveMass) {
  for (const double zeta : {0.0, 0.3, 1.0, 2.0}) {
    const ContactSpring s = contactSpring(spring(2e4, zeta), 0.4, 0.1);
    EXPECT_EQ(s.mass, 0.1);
    EXPECT_EQ(s.stiffness, 2e4);
    // m x'' + c x' + k x = 0 has damping ratio c / (2 sqrt(k m)).
    EXPECT_NEAR(s.damping / (2 * std::sqrt(s.stiffness * s.mass)), zeta, 1e-12);
  }
}

// One step of a mass m on a contact row with depth x [m] and normal velocity v [m/s] (> 0:
// separating): (1/m + cfm/dt) lambda = erp x / dt - v_free, lambda >= 0. Returns the force [N].
double rowForce(const SoftConstraint& soft, double m, double dt, double x, double v_free) {
  const double lambda = (soft.erp * x / dt - v_free) / (1 / m + soft.cfm / dt);
  return std::max(0.0, lambda) / dt;
}

TEST(ContactSpring, ErpCfmRowAppliesTheImplicitSpringDamperForce) {
  const double m = 0.25, dt = 0.0005;
  const ContactSpring s = contactSpring(spring(2e4, 0.7), m, 0.0);
  const SoftConstraint soft = softConstraint(s, dt);
  for (const double x : {0.0, 1e-5, 2e-4})
    for (const double v : {-0.3, -0.01, 0.0, 0.02}) {
      const double f = rowForce(soft, m, dt, x, v);
      if (f == 0) continue;  // the row would pull: no contact force
      const double v_end = v + f * dt / m, x_end = x - dt * v_end;
      // The force of the spring-damper at the end of the step (implicit Euler).
      EXPECT_NEAR(f, s.stiffness * x_end - s.damping * v_end, 1e-9 * (1 + std::abs(f))) << "x " << x << " v " << v;
    }
}

// Depth over time of a mass set down on the contact at rest (x = 0, v = 0) under gravity.
std::vector<double> settle(double zeta, double m, double dt, int steps) {
  const ContactSpring s = contactSpring(spring(2e4, zeta), m, 0.0);
  const SoftConstraint soft = softConstraint(s, dt);
  double x = 0, v = 0;
  std::vector<double> depth;
  for (int i = 0; i < steps; ++i) {
    const double v_free = v - kGravity * dt;
    v = v_free + rowForce(soft, m, dt, x, v_free) * dt / m;
    x -= dt * v;
    depth.push_back(x);
  }
  return depth;
}

TEST(ContactSpring, RestingMassSinksMgOverKAndCriticalDampingDoesNotOvershoot) {
  const double m = 0.1, dt = 0.0005, x_rest = m * kGravity / 2e4;
  const std::vector<double> critical = settle(1.0, m, dt, 4000);  // 2 s, omega = 447 rad/s
  EXPECT_NEAR(critical.back(), x_rest, 1e-9 * x_rest);
  EXPECT_LE(*std::max_element(critical.begin(), critical.end()), x_rest * (1 + 1e-9));
  const std::vector<double> light = settle(0.2, m, dt, 4000);  // underdamped: overshoots, then rests
  EXPECT_GT(*std::max_element(light.begin(), light.end()), 1.2 * x_rest);
  EXPECT_NEAR(light.back(), x_rest, 1e-6 * x_rest);
}

}  // namespace
}  // namespace graspsim
