// Physical truths every engine backend must reproduce, run on each engine compiled in.
#include <gtest/gtest.h>

#include <cstring>

#include "tests/core/physics/engine_rig.h"

namespace graspsim {
namespace {

using test::EngineRig;
using test::kChain;
using test::kNoGravity;
using test::kSkewBody;
using test::kTable;
using test::scene;
using test::withDt;

// The physical truths below use a 1 ms step unless they say otherwise.
constexpr double kDt = 0.001;

class EnginePhysics : public ::testing::TestWithParam<std::string> {};

TEST_P(EnginePhysics, RestingBoxStaysPut) {
  EngineRig h(GetParam(), scene(std::string(kTable) + R"(
    <body name="box" kind="rigid" material="wood" density="500" pos="0.1 -0.05 0.04" rpy="0 0 0.3">
      <geom type="box" size="0.12 0.08 0.08"/>
    </body>)"),
               withDt(kDt));
  const Pose X0 = h.state("box").X_WB;
  h.run(2.0);
  const Pose& X = h.state("box").X_WB;
  EXPECT_LT((X.translation() - X0.translation()).norm(), 1e-3);
  EXPECT_LT(rotationDistance(X.linear(), X0.linear()), 0.01);
  // The table carries the box's weight, through normals pointing up, inside the friction cone.
  double normal = 0;
  for (const Contact& c : h.contacts()) {
    const double up = (c.body_b == h.model().body("box") ? 1.0 : -1.0) * c.n_W.z();
    EXPECT_GT(up, 0.99);
    EXPECT_LE(c.friction_W.norm(), 0.5 * c.normal_force + 1e-6);
    normal += c.normal_force;
  }
  const double weight = h.model().bodies[h.model().body("box")].mass.mass * 9.81;
  EXPECT_NEAR(normal, weight, 0.02 * weight);
}

TEST_P(EnginePhysics, ContactNormalsPointFromAToBAndTheForcesOnABallCarryItsWeight) {
  EngineRig h(GetParam(), scene(std::string(kTable) + R"(
    <body name="ball" kind="rigid" material="wood" density="700" pos="0 0 0.03"><geom type="sphere" radius="0.03"/></body>)"));
  h.run(0.5);
  const ContactList contacts = h.contacts();
  ASSERT_FALSE(contacts.empty());
  const int ball = h.body("ball");
  Vec3 force_on_ball = Vec3::Zero();
  for (const Contact& c : contacts) {
    const Vec3 p_a = c.body_a == ball ? h.state("ball").X_WB.translation() : Vec3(0, 0, -0.05);
    const Vec3 p_b = c.body_b == ball ? h.state("ball").X_WB.translation() : Vec3(0, 0, -0.05);
    EXPECT_GT(c.n_W.dot(p_b - p_a), 0) << "normal must point from a to b";
    EXPECT_NEAR(c.n_W.norm(), 1.0, 1e-12);
    EXPECT_GE(c.depth, 0);
    EXPECT_NEAR(c.friction_W.dot(c.n_W), 0, 1e-9);
    force_on_ball += (c.body_b == ball ? 1.0 : -1.0) * c.force_on_b();
  }
  EXPECT_NEAR(force_on_ball.z(), h.weight("ball"), 0.01 * h.weight("ball"));
  EXPECT_LT(force_on_ball.head<2>().norm(), 1e-6);
}

TEST_P(EnginePhysics, FreeFallMatchesBallisticWithFirstOrderErrorThatHalvesWithDt) {
  auto fallError = [&](double dt) {
    EngineRig h(GetParam(), scene(R"(<body name="ball" kind="rigid" density="1000" pos="0 0 1">
                                      <geom type="sphere" radius="0.02"/></body>)"),
                withDt(dt));
    h.run(0.3);
    const double t = h.time();
    const double exact = 1.0 - 9.81 * t * t / 2;
    const double err = std::abs(h.state("ball").X_WB.translation().z() - exact);
    EXPECT_LE(err, 9.81 * t * dt * 1.01) << "dt " << dt;  // first-order integrator bound g t dt
    return err;
  };
  const double e1 = fallError(0.002), e2 = fallError(0.001);
  EXPECT_NEAR(e2 / e1, 0.5, 0.05);
}

class EngineIncline : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(EngineIncline, StickingAndSlidingFollowCoulomb) {
  const auto [engine, tan_offset] = GetParam();
  const double mu = 0.5;  // wood-wood in the built-in table
  const double angle = std::atan(mu + tan_offset);
  const std::string xml = scene(R"(<body name="ramp" kind="fixed" material="wood" rpy=")" + std::to_string(0.0) + " " +
                                std::to_string(angle) + R"( 0">
        <geom type="box" size="1 0.5 0.1" pos="0 0 -0.05"/>
      </body>
      <body name="block" kind="rigid" material="wood" density="600" parent="world" pos=")" +
                                std::to_string(0.03 * std::sin(angle)) + " 0 " + std::to_string(0.03 * std::cos(angle)) +
                                R"(" rpy="0 )" + std::to_string(angle) + R"( 0">
        <geom type="box" size="0.06 0.06 0.06"/>
      </body>)");
  EngineRig h(engine, xml, withDt(kDt));
  const Vec3 p0 = h.state("block").X_WB.translation();
  h.run(1.0);
  const double moved = (h.state("block").X_WB.translation() - p0).norm();
  if (tan_offset < 0) EXPECT_LT(moved, 0.002) << "should stick at tan = mu " << tan_offset;
  else EXPECT_GT(moved, 0.05) << "should slide at tan = mu + " << tan_offset;
}

TEST_P(EnginePhysics, KinematicBodyPushesRigidBoxAndIsNotSlowed) {
  EngineRig h(GetParam(), scene(std::string(kTable) + R"(
    <body name="pusher" kind="kinematic" pos="-0.1 0 0.05"><geom type="box" size="0.04 0.2 0.1"/></body>
    <body name="box" kind="rigid" material="wood" density="500" pos="0 0 0.03"><geom type="box" size="0.06 0.06 0.06"/></body>)"),
               withDt(kDt));
  h.moveKinematic("pusher", Twist{Vec3(0.1, 0, 0), Vec3::Zero()});
  const double x0 = h.state("box").X_WB.translation().x();
  h.run(1.0);
  EXPECT_NEAR(h.state("pusher").X_WB.translation().x(), -0.1 + 0.1 * h.time(), 1e-9);
  EXPECT_NEAR(h.state("pusher").V_WB.linear.x(), 0.1, 1e-9);
  EXPECT_GT(h.state("box").X_WB.translation().x() - x0, 0.02);
}

TEST_P(EnginePhysics, RevoluteJointHoldsItsAxisAndStopsAtItsLimit) {
  // A link hanging from a fixed support, released horizontally: it swings down to its limit.
  EngineRig h(GetParam(), scene(R"(<body name="support" kind="fixed" pos="0 0 1"><geom type="box" size="0.02 0.02 0.02"/></body>
    <body name="link" kind="rigid" parent="support" density="1000" pos="0 0 0" rpy="0 1.5707963 0">
      <joint name="hinge" type="revolute" axis="0 1 0" lower="-0.5" upper="0.5"/>
      <geom type="capsule" radius="0.01" length="0.2" pos="0 0 0.1"/>
    </body>)"),
               withDt(kDt));
  h.run(1.5);
  const Pose& X = h.state("link").X_WB;
  EXPECT_LT((X.translation() - Vec3(0, 0, 1)).norm(), 1e-3);  // pivot stays put
  // Rotation about y only; angle from its zero pose (pi/2 about y) clamped at +0.5 (it falls to +).
  const Mat3 R0 = rotationFromRpy(Vec3(0, 1.5707963, 0));
  const Eigen::AngleAxisd rel(R0.transpose() * X.linear());
  EXPECT_NEAR(std::abs(rel.axis().y()), 1.0, 1e-3);
  EXPECT_NEAR(rel.angle(), 0.5, 0.02);
}

TEST_P(EnginePhysics, SameInputsGiveBitIdenticalStates) {
  const std::string xml = scene(std::string(kTable) + R"(
    <body name="a" kind="rigid" density="500" pos="0 0 0.3" rpy="0.3 0.2 0.1"><geom type="box" size="0.05 0.07 0.03"/></body>
    <body name="b" kind="rigid" density="800" pos="0.01 0.02 0.5"><geom type="capsule" radius="0.02" length="0.05"/></body>
    <body name="c" kind="rigid" density="300" pos="-0.02 0 0.7"><geom type="sphere" radius="0.03"/></body>)");
  EngineRig h1(GetParam(), xml, withDt(kDt)), h2(GetParam(), xml, withDt(kDt));
  h1.run(1.0);
  h2.run(1.0);
  for (size_t b = 0; b < h1.bodies().size(); ++b) {
    EXPECT_EQ(0, std::memcmp(h1.bodies()[b].X_WB.data(), h2.bodies()[b].X_WB.data(), sizeof(double) * 16)) << b;
    EXPECT_EQ(0, std::memcmp(h1.bodies()[b].V_WB.linear.data(), h2.bodies()[b].V_WB.linear.data(), sizeof(double) * 3));
  }
}

// [moved here from the per-backend tests: the same checks on every engine]

TEST_P(EnginePhysics, BodyFrameStateRoundTripsWithOffCentreComAndRotatedPrincipalAxes) {
  EngineRig h(GetParam(), scene(kSkewBody));
  BodyState s;
  s.X_WB = makePose(Vec3(0.1, 0.2, 0.5), Vec3(0.3, -0.2, 0.7));
  s.V_WB.linear = Vec3(0.3, -0.1, 0.2);
  s.V_WB.angular = Vec3(1.0, -2.0, 0.5);
  h.engine().setBodyStates({s});
  std::vector<BodyState> got;
  h.engine().getBodyStates(got);
  EXPECT_LT((got[0].X_WB.matrix() - s.X_WB.matrix()).norm(), 1e-14);
  EXPECT_LT((got[0].V_WB.linear - s.V_WB.linear).norm(), 1e-14);
  EXPECT_LT((got[0].V_WB.angular - s.V_WB.angular).norm(), 1e-14);
}

TEST_P(EnginePhysics, FreeSpinningSkewBodyKeepsItsComOnTheBallisticPath) {
  // Gravity acts at the COM: the COM (not the body origin) must follow the parabola.
  EngineRig h(GetParam(), scene(kSkewBody));
  h.bodies()[0].V_WB.angular = Vec3(3, -1, 2);
  h.engine().setBodyStates(h.bodies());
  const Vec3 com = h.model().bodies[0].mass.com;
  const BodyState s0 = h.state("skew");
  const Vec3 c0 = s0.X_WB * com;
  const Vec3 v0 = s0.V_WB.linear + s0.V_WB.angular.cross(s0.X_WB.linear() * com);  // COM velocity
  h.run(0.2);
  const BodyState& s1 = h.state("skew");
  const Vec3 c1 = s1.X_WB * com;
  const Vec3 expected = c0 + 0.2 * v0 + 0.5 * 0.2 * 0.2 * h.model().gravity;
  EXPECT_LT((c1 - expected).head<2>().norm(), 1e-9);
  EXPECT_NEAR(c1.z(), expected.z(), 9.81 * 0.2 * h.engine().config().dt);
  // The body-origin velocity is the COM's transported to the origin.
  const Vec3 v_com = s1.V_WB.linear + s1.V_WB.angular.cross(s1.X_WB.linear() * com);
  EXPECT_LT((v_com.head<2>() - v0.head<2>()).norm(), 1e-9);
}

TEST_P(EnginePhysics, JointPositionsKeepTheSignOfJointPositionFromPoses) {
  EngineRig h(GetParam(), scene(std::string(kNoGravity) + kChain));
  h.sim().q[h.model().joint("hinge")] = 0.3;
  h.sim().q[h.model().joint("slide")] = 0.02;
  h.sim().q[h.model().joint("world_hinge")] = -0.7;
  h.reset();
  EXPECT_NEAR(h.jointPosition("hinge"), 0.3, 1e-12);
  h.step();
  EXPECT_NEAR(h.jointPosition("hinge"), 0.3, 1e-6);
  EXPECT_NEAR(h.jointPosition("slide"), 0.02, 1e-6);
  EXPECT_NEAR(h.jointPosition("world_hinge"), -0.7, 1e-6);
}

TEST_P(EnginePhysics, JointLimitsStopOnTheSideTheyBelongTo) {
  for (const double push : {1.0, -1.0}) {
    EngineRig h(GetParam(), scene(std::string(kNoGravity) + kChain));
    for (const char* name : {"hinge", "slide", "world_hinge"}) {
      // A generalised push on the child only, in the joint's positive direction (or negative).
      const JointAttachment& a = h.attachment(name);
      const Vec3 axis_W = h.jointAxis(name);
      if (h.model().joints[a.joint].type == JointType::Revolute) h.input().torque_W[a.child_body] += 0.05 * push * axis_W;
      else h.input().force_W[a.child_body] += 0.5 * push * axis_W;
    }
    h.run(1.0);
    for (const char* name : {"hinge", "slide", "world_hinge"}) {
      const JointLimits& lim = h.model().joints[h.model().joint(name)].limits;
      const double range = lim.upper - lim.lower;
      EXPECT_NEAR(h.jointPosition(name), push > 0 ? lim.upper : lim.lower, 0.02 * range) << name << " push " << push;
    }
  }
}

std::vector<std::string> engines() { return availableEngines(); }

INSTANTIATE_TEST_SUITE_P(Engines, EnginePhysics, ::testing::ValuesIn(engines()),
                         [](const auto& info) { return info.param; });
INSTANTIATE_TEST_SUITE_P(Engines, EngineIncline,
                         ::testing::Combine(::testing::ValuesIn(engines()), ::testing::Values(-0.05, 0.05)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + (std::get<1>(info.param) < 0 ? "_sticks" : "_slides");
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(EnginePhysics);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(EngineIncline);

}  // namespace
}  // namespace graspsim
