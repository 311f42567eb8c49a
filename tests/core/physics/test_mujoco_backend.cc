// MuJoCo backend specifics: contact conventions, the explicit per-pair friction, friction cones,
// kinematic bodies' velocity in contacts, meshes (convex hulls), the tree mapping of joints,
// determinism across threads and after teleports, bad inputs and MuJoCo's auto-reset.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <thread>

#include "tests/core/physics/engine_rig.h"

namespace graspsim {
namespace {

using test::EngineRig;
using test::identical;
using test::kObjects;
using test::kTable;
using test::scene;

// A MuJoCo engine on an inline scene (engine_rig.h).
class Mujoco : public EngineRig {
 public:
  explicit Mujoco(const std::string& xml, PhysicsConfig config = {}) : EngineRig("mujoco", xml, config) {}
  Mujoco(SceneModelPtr model, PhysicsConfig config) : EngineRig("mujoco", std::move(model), config) {}
};

class MujocoBackend : public ::testing::Test {
 protected:
  void SetUp() override { GRASPSIM_SKIP_UNLESS_ENGINE("mujoco"); }
};

TEST_F(MujocoBackend, PointsWithinTheMarginCarryNoForce) {
  // Resting 0.5 mm above the table (within the 1 mm margin) in zero gravity: a point, no force.
  Mujoco mj(scene(std::string(test::kNoGravity) + kTable + R"(
    <body name="box" kind="rigid" density="500" pos="0 0 0.0505"><geom type="box" size="0.1 0.1 0.1"/></body>)"));
  mj.step(2);
  const ContactList contacts = mj.contacts();
  ASSERT_FALSE(contacts.empty());
  for (const Contact& c : contacts) {
    EXPECT_EQ(c.depth, 0);
    EXPECT_EQ(c.normal_force, 0);
  }
  EXPECT_NEAR(mj.state("box").X_WB.translation().z(), 0.0505, 1e-12);
}

// A block on a slope of friction mu (pair table) tilted by `angle`, the slope's down direction
// turned by `yaw` about the vertical (so that it is diagonal to any fixed tangent axes).
double slide(const std::string& contact_table, double mu, double tan_offset, double yaw) {
  const double angle = std::atan(mu + tan_offset);
  const Pose X_WR = makePose(Vec3::Zero(), Vec3(0, angle, yaw));
  const Vec3 p = X_WR * Vec3(0, 0, 0.03);
  const std::string rpy = "0 " + std::to_string(angle) + " " + std::to_string(yaw);
  Mujoco mj(scene(contact_table + R"(<body name="ramp" kind="fixed" material="wood" rpy=")" + rpy + R"(">
        <geom type="box" size="1 1 0.1" pos="0 0 -0.05"/></body>
      <body name="block" kind="rigid" material="rubber" density="600" pos=")" + std::to_string(p.x()) + " " +
                  std::to_string(p.y()) + " " + std::to_string(p.z()) + "\" rpy=\"" + rpy + R"(">
        <geom type="box" size="0.06 0.06 0.06"/></body>)"));
  const Vec3 p0 = mj.state("block").X_WB.translation();
  mj.run(1.0);
  return (mj.state("block").X_WB.translation() - p0).norm();
}

TEST_F(MujocoBackend, FrictionIsThePairsAndCircularAlongADiagonalSlope) {
  // A table entry of its own for rubber on wood (MuJoCo's own rule would take the larger of two
  // per-geom frictions); the explicit <pair> carries it.
  const std::string table = R"(<contact a="rubber" b="wood" friction="0.9"/>)";
  for (const double yaw : {0.0, kPi / 8, kPi / 4}) {
    EXPECT_LT(slide(table, 0.9, -0.05, yaw), 0.002) << "yaw " << yaw;
    EXPECT_GT(slide(table, 0.9, 0.05, yaw), 0.05) << "yaw " << yaw;
  }
}

TEST_F(MujocoBackend, KinematicPlateCarriesABoxByFriction) {
  // A kinematic conveyor plate: only its velocity (not a penetration) can drag the box along.
  // MuJoCo's mocap bodies have no velocity for the solver; our kinematic bodies do.
  Mujoco mj(scene(R"(<body name="plate" kind="kinematic" pos="0 0 -0.01"><geom type="box" size="1 1 0.02"/></body>
    <body name="box" kind="rigid" material="wood" density="500" pos="0 0 0.03"><geom type="box" size="0.06 0.06 0.06"/></body>)"));
  mj.run(0.2);
  mj.moveKinematic("plate", Twist{Vec3(0.2, 0, 0), Vec3::Zero()});
  mj.run(0.5);
  EXPECT_NEAR(mj.state("plate").X_WB.translation().x(), 0.2 * 0.5, 1e-9);
  EXPECT_NEAR(mj.state("box").V_WB.linear.x(), 0.2, 0.01);
}

TEST_F(MujocoBackend, KinematicBodyCarriesAJointedRigidChild) {
  Mujoco mj(scene(R"(<gravity value="0 0 0"/>
    <body name="palm" kind="kinematic" pos="0 0 0.5"><geom type="cylinder" radius="0.03" length="0.02"/>
      <body name="finger" kind="rigid" pos="0 0 0.02" density="1000">
        <joint name="knuckle" type="revolute" axis="0 1 0" lower="-1" upper="1"/>
        <geom type="capsule" radius="0.01" length="0.06" pos="0 0 0.04"/>
      </body>
    </body>)"));
  const int palm = mj.body("palm");
  const double dt = mj.engine().config().dt;
  for (BodyState& s : mj.bodies()) s.V_WB = Twist{Vec3(0.2, 0, 0.1), Vec3(0, 0, 1.0)};
  mj.engine().setBodyStates(mj.bodies());
  for (int i = 0; i < 1000; ++i) {
    BodyState& t = mj.input().kinematic_target[palm];
    t = mj.bodies()[palm];
    t.X_WB.translation() += t.V_WB.linear * dt;
    t.X_WB.linear() = axisAngle(Vec3::UnitZ(), dt) * t.X_WB.linear();
    mj.step();
  }
  const Pose X_WJ = mj.state("palm").X_WB * makePose(Vec3(0, 0, 0.02));
  EXPECT_NEAR(mj.state("palm").X_WB.translation().x(), 0.2 * 1000 * dt, 1e-9);
  EXPECT_LT((mj.state("finger").X_WB.translation() - X_WJ.translation()).norm(), 1e-9);  // a tree: exact
  EXPECT_NEAR(mj.jointPosition("knuckle"), 0.0, 1e-3);
}

// Wrenches become generalised forces in one pass over the tree (applyWrenches): one step from rest
// without gravity gives Newton–Euler's velocities for a free box (force and torque at its COM) and
// for a hinged arm (a torque about its axis, the pair's other half on its fixed parent, and a force
// at its COM 0.1 m from the axis).
TEST_F(MujocoBackend, BodyWrenchesAccelerateFreeAndHingedBodiesAsNewtonEulerSays) {
  Mujoco mj(scene(R"(<gravity value="0 0 0"/>
    <body name="box" kind="rigid" pos="0 0 1" density="1000"><geom type="box" size="0.1 0.2 0.3"/></body>
    <body name="base" kind="fixed" pos="1 0 1"><geom type="sphere" radius="0.01"/>
      <body name="arm" kind="rigid" density="1000">
        <joint name="hinge" type="revolute" axis="0 1 0" lower="-3" upper="3"/>
        <geom type="box" size="0.02 0.02 0.2" pos="0 0 0.1"/>
      </body>
    </body>)"));
  const double dt = mj.engine().config().dt;
  const Vec3 force(1, 2, 3), torque(0.1, -0.2, 0.05);  // [N], [N m]
  const double arm_torque = 0.05;                      // [N m] about the hinge (world y)
  const Vec3 arm_force(0.3, 0, 0);                     // [N] at the arm's COM, 0.1 m above the hinge
  mj.input().force_W[mj.body("box")] = force;
  mj.input().torque_W[mj.body("box")] = torque;
  mj.input().torque_W[mj.body("arm")] = Vec3(0, arm_torque, 0);
  mj.input().force_W[mj.body("arm")] = arm_force;
  mj.step();
  const double m = 6.0;  // [kg] 1000 kg/m^3 * 0.1 * 0.2 * 0.3 m^3
  const Vec3 I = m / 12 * Vec3(0.2 * 0.2 + 0.3 * 0.3, 0.1 * 0.1 + 0.3 * 0.3, 0.1 * 0.1 + 0.2 * 0.2);
  const BodyState& box = mj.state("box");
  EXPECT_LT((box.V_WB.linear - force / m * dt).norm(), 1e-12);
  EXPECT_LT((box.V_WB.angular - torque.cwiseQuotient(I) * dt).norm(), 1e-9);
  const double arm_m = 1000 * 0.02 * 0.02 * 0.2, arm_I = arm_m * (0.02 * 0.02 + 0.2 * 0.2) / 12 + arm_m * 0.1 * 0.1;
  const double about_axis = arm_torque + 0.1 * arm_force.x();  // [N m] (0, 0, 0.1) x F, its y part
  EXPECT_NEAR(mj.state("arm").V_WB.angular.y(), about_axis / arm_I * dt, 1e-9 * about_axis / arm_I * dt);
  EXPECT_LT(std::abs(mj.state("arm").V_WB.angular.x()) + std::abs(mj.state("arm").V_WB.angular.z()), 1e-12);
}

TEST_F(MujocoBackend, CoupledJointFollowsItsMasterThroughTheEqualityAlone) {
  // Two fingers on a kinematic palm, no gravity; "follower" mimics "master" with a gain and an
  // offset that are neither 1 nor 0 (so polycoef's order is checked). Only the master gets a
  // torque: the follower has no controller, so only the engine's coupling can move it.
  const double gain = -0.5, offset = 0.1;  // [rad/rad], [rad]
  Mujoco mj(scene(std::string(test::kNoGravity) + R"(
    <body name="palm" kind="kinematic" pos="0 0 0.5"><geom type="box" size="0.1 0.04 0.02"/>
      <body name="master" kind="rigid" pos="-0.04 0 0.02" density="1000">
        <joint name="master" type="revolute" axis="0 1 0" lower="-1.2" upper="1.2"/>
        <geom type="capsule" radius="0.01" length="0.06" pos="0 0 0.04"/>
      </body>
      <body name="follower" kind="rigid" pos="0.04 0 0.02" density="1000">
        <joint name="follower" type="revolute" axis="0 1 0" lower="-1.2" upper="1.2" mimic="master" gain=")" +
                  std::to_string(gain) + "\" offset=\"" + std::to_string(offset) + R"("/>
        <geom type="capsule" radius="0.01" length="0.06" pos="0 0 0.04"/>
      </body>
    </body>)"));
  mj.sim().q[mj.model().joint("follower")] = offset;  // a start that keeps the coupling
  mj.reset();
  const int master = mj.body("master");
  double worst = 0;  // [rad] largest coupling error over the run
  for (int i = 0; i < 800; ++i) {  // 0.4 s
    mj.input().torque_W[master] = 4e-4 * mj.jointAxis("master");  // [N m]
    mj.step();
    worst = std::max(worst, std::abs(mj.jointPosition("follower") - (gain * mj.jointPosition("master") + offset)));
  }
  EXPECT_GT(mj.jointPosition("master"), 0.3) << "[rad] the master should have turned";
  EXPECT_LT(worst, 2e-3) << "[rad] the follower should follow gain * master + offset";
  std::printf("master %.3f rad, follower %.3f rad, worst coupling error %.3g rad\n", mj.jointPosition("master"),
              mj.jointPosition("follower"), worst);
}

TEST_F(MujocoBackend, JointedAndWeldedBodiesRoundTripTheirStates) {
  // The chain's bodies are MuJoCo tree children: their states become joint coordinates and back.
  Mujoco mj(scene(std::string(test::kNoGravity) + test::kChain + R"(
    <body name="tool" kind="rigid" parent="slider" pos="0 0.03 0" density="500"><geom type="sphere" radius="0.01"/></body>)"));
  mj.sim().q[mj.model().joint("hinge")] = 0.4;
  mj.sim().q[mj.model().joint("slide")] = -0.01;
  mj.sim().qd[mj.model().joint("hinge")] = 0.7;
  mj.sim().qd[mj.model().joint("slide")] = 0.05;
  mj.reset();
  std::vector<BodyState> got;
  mj.engine().getBodyStates(got);
  for (size_t b = 0; b < got.size(); ++b) {
    EXPECT_LT((got[b].X_WB.matrix() - mj.bodies()[b].X_WB.matrix()).norm(), 1e-12) << mj.model().bodies[b].name;
    EXPECT_LT((got[b].V_WB.linear - mj.bodies()[b].V_WB.linear).norm(), 1e-12) << mj.model().bodies[b].name;
    EXPECT_LT((got[b].V_WB.angular - mj.bodies()[b].V_WB.angular).norm(), 1e-12) << mj.model().bodies[b].name;
  }
}

TEST_F(MujocoBackend, MeshBodiesRestOnTheTableOnTheirHulls) {
  for (const char* mesh : {"soda_can", "cereal_box", "bottle"}) {
    SCOPED_TRACE(mesh);
    Mujoco mj(scene(std::string(kTable) + "<body name=\"obj\" kind=\"rigid\" material=\"plastic\" density=\"300\">"
                                          "<geom type=\"mesh\" file=\"" + mesh + ".obj\"/></body>"));
    mj.run(0.3);
    const Pose X0 = mj.state("obj").X_WB;
    mj.run(1.0);
    EXPECT_LT((mj.state("obj").X_WB.translation() - X0.translation()).norm(), 1e-4);
    EXPECT_LT(rotationDistance(mj.state("obj").X_WB.linear(), X0.linear()), 1e-3);
    double normal = 0;
    for (const Contact& c : mj.contacts()) normal += c.normal_force;
    EXPECT_NEAR(normal, mj.weight("obj"), 0.02 * mj.weight("obj"));
    EXPECT_GE(mj.contacts().size(), 3u) << "multi-point convex collision must support the hull";
  }
}

// How far two boxes (half extents h, centres and axes in the world) overlap along their least
// separating axis (separating-axis theorem: 15 axes); negative: the gap between them [m].
double boxOverlap(const Vec3& h, const Pose& A, const Pose& B) {
  std::vector<Vec3> axes;
  for (int i = 0; i < 3; ++i) axes.push_back(A.linear().col(i)), axes.push_back(B.linear().col(i));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Vec3 n = A.linear().col(i).cross(B.linear().col(j));
      if (n.norm() > 1e-9) axes.push_back(n.normalized());
    }
  double least = std::numeric_limits<double>::infinity();
  for (const Vec3& n : axes) {
    double reach = 0;
    for (int k = 0; k < 3; ++k) reach += h[k] * (std::abs(A.linear().col(k).dot(n)) + std::abs(B.linear().col(k).dot(n)));
    least = std::min(least, reach - std::abs((B.translation() - A.translation()).dot(n)));
  }
  return least;
}

TEST_F(MujocoBackend, BoxesNearlyFaceToFaceGetTheirTrueDepthAndNoPhantomPoint) {
  // Two rigid pad-sized boxes at the relative pose the SDH's f1 and thumb distal pads had over the
  // lying tube, moved `approach` closer along the line of their centres. MuJoCo 2.2.2's analytic
  // box-box collider gave a phantom point 17.7 mm deep at 0.5 mm (the boxes 0.91 mm apart) and
  // half the true depth at 3 mm; the engine collides a rigid body's boxes as hulls instead.
  const Vec3 size(0.0148, 0.024, 0.0442), offset(0.009593493219743985, -0.028537165312765, 0.026816992509230905);
  const Vec3 rpy(-1.4262903438025463, 0.7867672147898584, 1.1269064018983703);
  for (const double approach : {0.0005, 0.003}) {
    SCOPED_TRACE(approach);
    const Pose A = makePose(Vec3(0, 0, 0.3), Vec3(0, 0, 0));
    const Pose B = makePose(A.translation() + offset - approach * offset.normalized(), rpy);
    const auto pos = [](const Pose& X) {
      char out[200];
      std::snprintf(out, sizeof out, "%.17g %.17g %.17g", X.translation().x(), X.translation().y(), X.translation().z());
      return std::string(out);
    };
    char rpy_text[200];
    std::snprintf(rpy_text, sizeof rpy_text, "%.17g %.17g %.17g", rpy.x(), rpy.y(), rpy.z());
    const std::string box = R"(<geom type="box" size="0.0148 0.024 0.0442"/></body>)";
    Mujoco mj(scene(std::string(test::kNoGravity) + R"(<body name="a" kind="rigid" material="rubber" density="1000" pos=")" +
                    pos(A) + "\">" + box + R"(<body name="b" kind="rigid" material="rubber" density="1000" pos=")" + pos(B) +
                    "\" rpy=\"" + rpy_text + "\">" + box));
    mj.step(1);
    double deepest = 0;
    for (const Contact& c : mj.contacts()) deepest = std::max(deepest, c.depth);
    const double overlap = boxOverlap(0.5 * size, A, B);
    if (overlap < 0) {
      EXPECT_EQ(deepest, 0) << "the boxes are " << -overlap << " m apart";
    } else {
      EXPECT_GT(deepest, 0.75 * overlap) << "exact overlap " << overlap << " m";
      EXPECT_LT(deepest, 1.4 * overlap) << "exact overlap " << overlap << " m";  // the convex collider's depth is not the least one
    }
  }
}

std::vector<BodyState> runAlone(const SceneModelPtr& model, int steps) {
  Mujoco mj(model, PhysicsConfig{});
  mj.step(steps);
  return mj.bodies();
}

SceneModelPtr meshPile() {
  std::string xml = kTable;
  const char* objects[] = {"soda_can", "mug", "banana", "cereal_box"};
  for (int i = 0; i < 4; ++i)
    xml += "<include file=\"" + std::string(objects[i]) + ".xml\" pos=\"" + std::to_string(-0.15 + 0.1 * i) + " 0 " +
           std::to_string(0.01 * (i + 1)) + "\" rpy=\"0.2 0.1 0\"/>";
  return loadSceneString(scene(xml), "<test>", kObjects);
}

TEST_F(MujocoBackend, EnginesInTwoThreadsAndAfterATeleportMatchAFreshEngine) {
  const SceneModelPtr model = meshPile();
  const std::vector<BodyState> alone = runAlone(model, 600);
  std::vector<BodyState> a, b;
  std::thread ta([&] { a = runAlone(model, 600); });
  std::thread tb([&] { b = runAlone(model, 600); });
  ta.join();
  tb.join();
  EXPECT_TRUE(identical(alone, a));
  EXPECT_TRUE(identical(alone, b));
  // A used engine teleported back to the start runs like a fresh one (no warm start carried over).
  Mujoco used(model, PhysicsConfig{});
  used.step(300);
  used.reset();
  used.step(600);
  EXPECT_TRUE(identical(alone, used.bodies()));
}

TEST_F(MujocoBackend, NonFiniteInputsPoisonOnlyTheirBodyAndNeverCrash) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Mujoco mj(scene(std::string(kTable) + R"(
    <body name="a" kind="rigid" density="500" pos="0 0 0.05"><geom type="box" size="0.1 0.1 0.1"/></body>
    <body name="b" kind="rigid" density="500" pos="0.3 0 0.05"><geom type="box" size="0.1 0.1 0.1"/></body>
    <body name="c" kind="rigid" density="500" pos="0 0.3 0.05"><geom type="box" size="0.1 0.1 0.1"/></body>
    <body name="k" kind="kinematic" pos="-0.3 0 0.05"><geom type="box" size="0.1 0.1 0.1"/></body>)"));
  std::vector<BodyState> states = mj.bodies();
  states[mj.body("a")].X_WB.translation().x() = nan;
  mj.engine().setBodyStates(states);
  mj.input().force_W[mj.body("b")] = Vec3(nan, 0, 0);
  mj.input().kinematic_target[mj.body("k")].V_WB.angular = Vec3(0, std::numeric_limits<double>::infinity(), 0);
  mj.step(10);
  EXPECT_TRUE(std::isnan(mj.state("a").X_WB.translation().x()));
  EXPECT_TRUE(std::isnan(mj.state("b").V_WB.linear.x()));
  EXPECT_TRUE(std::isnan(mj.state("k").X_WB.translation().x()));
  // MuJoCo would have reset every body to its initial pose; the healthy one went on resting.
  EXPECT_TRUE(mj.state("c").X_WB.matrix().allFinite());
  EXPECT_NEAR(mj.state("c").X_WB.translation().y(), 0.3, 1e-6);
  mj.input().force_W[mj.body("b")].setZero();
  mj.input().kinematic_target[mj.body("k")].V_WB.angular.setZero();
  mj.reset();
  mj.run(0.2);
  for (const char* name : {"a", "b", "k"}) EXPECT_TRUE(mj.state(name).X_WB.matrix().allFinite()) << name;
  EXPECT_NEAR(mj.state("a").X_WB.translation().z(), 0.05, 1e-3);
}

TEST_F(MujocoBackend, HugeVelocitiesEndInNaNStatesNotAReset) {
  Mujoco mj(scene(std::string(kTable) + R"(<body name="a" kind="rigid" density="500" pos="0 0 0.05"><geom type="box" size="0.1 0.1 0.1"/></body>)"));
  mj.bodies()[mj.body("a")].V_WB.angular = Vec3(1e200, 0, 0);
  mj.engine().setBodyStates(mj.bodies());
  mj.step(3);
  EXPECT_FALSE(mj.state("a").X_WB.matrix().allFinite());
}

TEST_F(MujocoBackend, ScenesMujocoCannotRepresentAreInputErrorsNamingTheBodyAndGeometry) {
  const SceneModelPtr good = loadSceneString(scene(std::string(kTable) + R"(
    <body name="crate" kind="rigid" density="500" pos="0 0 0.05"><geom name="shell" type="mesh" file="cereal_box.obj"/></body>)"),
                                             "<test>", kObjects);
  PhysicsConfig config;
  config.engine = "mujoco";
  auto expectError = [&](const std::shared_ptr<SceneModel>& model, const std::string& a, const std::string& b) {
    try {
      createPhysicsEngine(model, config);
      FAIL() << "expected InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(a), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(b), std::string::npos) << e.what();
    }
  };
  auto massless = std::make_shared<SceneModel>(*good);
  massless->bodies[massless->body("crate")].mass.mass = 0;
  expectError(massless, "crate", "mass");
  auto meshless = std::make_shared<SceneModel>(*good);
  std::get<MeshShape>(meshless->bodies[meshless->body("crate")].geometries[0].shape).mesh = std::make_shared<TriMesh>();
  expectError(meshless, "crate", "shell");
  auto sizeless = std::make_shared<SceneModel>(*good);
  sizeless->bodies[sizeless->body("crate")].geometries[0].shape = SphereShape{0.0};
  expectError(sizeless, "'shell' of body 'crate'", "sizes > 0");
}

TEST_F(MujocoBackend, ReportsItsCapabilities) {
  Mujoco mj(scene(kTable));
  const EngineCapabilities c = mj.engine().capabilities();
  EXPECT_TRUE(c.joint_limits && c.kinematic_bodies && c.contact_forces && c.deterministic);
  EXPECT_EQ(mj.engine().name(), "mujoco");
}

}  // namespace
}  // namespace graspsim
