// Physical truths every engine backend must reproduce, run on each engine compiled in.
#include <gtest/gtest.h>

#include <cstring>

#include "core/io/scene_xml.h"
#include "core/physics/physics_engine.h"
#include "core/scene/state.h"

namespace graspsim {
namespace {

const char* kTable = R"(<body name="table" kind="fixed" material="wood">
  <geom type="box" size="1 1 0.1" pos="0 0 -0.05"/>
</body>)";

// A model and an engine stepped with no forces but gravity; kinematic bodies may be given a
// constant velocity.
class EngineHarness {
 public:
  EngineHarness(const std::string& xml, const std::string& engine, double dt = 0.001) {
    model_ = loadSceneString(xml);
    PhysicsConfig config;
    config.engine = engine;
    config.dt = dt;
    engine_ = createPhysicsEngine(model_, config);
    state_ = makeInitialState(*model_);
    bodies_ = bodyStatesFromState(*model_, state_);
    engine_->setBodyStates(bodies_);
    input_.resize(model_->bodies.size());
    kinematic_velocity_.assign(model_->bodies.size(), Vec3::Zero());
  }
  void setKinematicVelocity(const std::string& body, const Vec3& v) { kinematic_velocity_[model_->body(body)] = v; }
  void run(double seconds) {
    const double dt = engine_->config().dt;
    const int steps = static_cast<int>(std::lround(seconds / dt));
    for (int i = 0; i < steps; ++i) {
      for (size_t b = 0; b < model_->bodies.size(); ++b) {
        if (model_->bodies[b].kind != BodyKind::Kinematic) continue;
        BodyState& t = input_.kinematic_target[b];
        t = bodies_[b];
        t.X_WB.translation() += kinematic_velocity_[b] * dt;
        t.V_WB.linear = kinematic_velocity_[b];
      }
      engine_->step(input_);
      engine_->getBodyStates(bodies_);
      time_ += dt;
    }
  }
  const BodyState& body(const std::string& name) const { return bodies_[model_->body(name)]; }
  const std::vector<BodyState>& bodies() const { return bodies_; }
  ContactList contacts() const {
    ContactList c;
    engine_->getContacts(c);
    return c;
  }
  const SceneModel& model() const { return *model_; }
  double time() const { return time_; }

 private:
  SceneModelPtr model_;
  std::unique_ptr<PhysicsEngine> engine_;
  SimState state_;
  std::vector<BodyState> bodies_;
  StepInput input_;
  std::vector<Vec3> kinematic_velocity_;
  double time_ = 0;
};

class EnginePhysics : public ::testing::TestWithParam<std::string> {};

std::string scene(const std::string& inner) { return "<graspsim>\n" + inner + "\n</graspsim>"; }

TEST_P(EnginePhysics, RestingBoxStaysPut) {
  EngineHarness h(scene(std::string(kTable) + R"(
    <body name="box" kind="rigid" material="wood" density="500" pos="0.1 -0.05 0.04" rpy="0 0 0.3">
      <geom type="box" size="0.12 0.08 0.08"/>
    </body>)"),
                  GetParam());
  const Pose X0 = h.body("box").X_WB;
  h.run(2.0);
  const Pose& X = h.body("box").X_WB;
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

TEST_P(EnginePhysics, FreeFallMatchesBallisticWithFirstOrderErrorThatHalvesWithDt) {
  auto fallError = [&](double dt) {
    EngineHarness h(scene(R"(<body name="ball" kind="rigid" density="1000" pos="0 0 1">
                               <geom type="sphere" radius="0.02"/></body>)"),
                    GetParam(), dt);
    h.run(0.3);
    const double t = h.time();
    const double exact = 1.0 - 9.81 * t * t / 2;
    const double err = std::abs(h.body("ball").X_WB.translation().z() - exact);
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
  EngineHarness h(xml, engine);
  const Vec3 p0 = h.body("block").X_WB.translation();
  h.run(1.0);
  const double moved = (h.body("block").X_WB.translation() - p0).norm();
  if (tan_offset < 0) EXPECT_LT(moved, 0.002) << "should stick at tan = mu " << tan_offset;
  else EXPECT_GT(moved, 0.05) << "should slide at tan = mu + " << tan_offset;
}

TEST_P(EnginePhysics, KinematicBodyPushesRigidBoxAndIsNotSlowed) {
  EngineHarness h(scene(std::string(kTable) + R"(
    <body name="pusher" kind="kinematic" pos="-0.1 0 0.05"><geom type="box" size="0.04 0.2 0.1"/></body>
    <body name="box" kind="rigid" material="wood" density="500" pos="0 0 0.03"><geom type="box" size="0.06 0.06 0.06"/></body>)"),
                  GetParam());
  h.setKinematicVelocity("pusher", Vec3(0.1, 0, 0));
  const double x0 = h.body("box").X_WB.translation().x();
  h.run(1.0);
  EXPECT_NEAR(h.body("pusher").X_WB.translation().x(), -0.1 + 0.1 * h.time(), 1e-9);
  EXPECT_NEAR(h.body("pusher").V_WB.linear.x(), 0.1, 1e-9);
  EXPECT_GT(h.body("box").X_WB.translation().x() - x0, 0.02);
}

TEST_P(EnginePhysics, RevoluteJointHoldsItsAxisAndStopsAtItsLimit) {
  // A link hanging from a fixed support, released horizontally: it swings down to its limit.
  EngineHarness h(scene(R"(<body name="support" kind="fixed" pos="0 0 1"><geom type="box" size="0.02 0.02 0.02"/></body>
    <body name="link" kind="rigid" parent="support" density="1000" pos="0 0 0" rpy="0 1.5707963 0">
      <joint name="hinge" type="revolute" axis="0 1 0" lower="-0.5" upper="0.5"/>
      <geom type="capsule" radius="0.01" length="0.2" pos="0 0 0.1"/>
    </body>)"),
                  GetParam());
  h.run(1.5);
  const Pose& X = h.body("link").X_WB;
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
  EngineHarness h1(xml, GetParam()), h2(xml, GetParam());
  h1.run(1.0);
  h2.run(1.0);
  for (size_t b = 0; b < h1.bodies().size(); ++b) {
    EXPECT_EQ(0, std::memcmp(h1.bodies()[b].X_WB.data(), h2.bodies()[b].X_WB.data(), sizeof(double) * 16)) << b;
    EXPECT_EQ(0, std::memcmp(h1.bodies()[b].V_WB.linear.data(), h2.bodies()[b].V_WB.linear.data(), sizeof(double) * 3));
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
