// ODE backend specifics: joint sign conventions, contact conventions, meshes,
// friction direction, determinism across threads and instances, bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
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

// An ODE engine on an inline scene (engine_rig.h).
class Ode : public EngineRig {
 public:
  explicit Ode(const std::string& xml, PhysicsConfig config = {}) : EngineRig("ode", xml, config) {}
  Ode(SceneModelPtr model, PhysicsConfig config) : EngineRig("ode", std::move(model), config) {}
};

class OdeBackend : public ::testing::Test {
 protected:
  void SetUp() override { GRASPSIM_SKIP_UNLESS_ENGINE("ode"); }
};

TEST_F(OdeBackend, ContactNormalsPointFromAToBAndForcesCarryTheWeight) {
  Ode ode(scene(std::string(kTable) + R"(
    <body name="ball" kind="rigid" material="wood" density="700" pos="0 0 0.03"><geom type="sphere" radius="0.03"/></body>)"));
  ode.run(0.5);
  const ContactList contacts = ode.contacts();
  ASSERT_FALSE(contacts.empty());
  Vec3 force_on_ball = Vec3::Zero();
  for (const Contact& c : contacts) {
    const Vec3 p_a = c.body_a == ode.body("ball") ? ode.state("ball").X_WB.translation() : Vec3(0, 0, -0.05);
    const Vec3 p_b = c.body_b == ode.body("ball") ? ode.state("ball").X_WB.translation() : Vec3(0, 0, -0.05);
    EXPECT_GT(c.n_W.dot(p_b - p_a), 0) << "normal must point from a to b";
    EXPECT_NEAR(c.n_W.norm(), 1.0, 1e-12);
    EXPECT_GE(c.depth, 0);
    EXPECT_NEAR(c.friction_W.dot(c.n_W), 0, 1e-12);
    force_on_ball += (c.body_b == ode.body("ball") ? 1.0 : -1.0) * c.force_on_b();
  }
  EXPECT_NEAR(force_on_ball.z(), ode.weight("ball"), 0.01 * ode.weight("ball"));
  EXPECT_LT(force_on_ball.head<2>().norm(), 1e-9);
}

void expectRestsStill(Ode& ode, const std::string& name, double seconds) {
  ode.run(0.3);  // settle onto the contact springs
  const Pose X0 = ode.state(name).X_WB;
  ode.run(seconds);
  const BodyState& s = ode.state(name);
  EXPECT_LT((s.X_WB.translation() - X0.translation()).norm(), 1e-4) << name;
  EXPECT_LT(rotationDistance(s.X_WB.linear(), X0.linear()), 1e-3) << name;
  EXPECT_LT(s.V_WB.linear.norm(), 1e-3) << name;
  double normal = 0;
  for (const Contact& c : ode.contacts())
    if (c.body_a == ode.body(name) || c.body_b == ode.body(name)) normal += c.normal_force;
  EXPECT_NEAR(normal, ode.weight(name), 0.02 * ode.weight(name)) << name;
}

TEST_F(OdeBackend, MeshBodiesRestOnTheTable) {
  for (const char* mesh : {"soda_can", "cereal_box", "bottle"}) {
    Ode ode(scene(std::string(kTable) + "<body name=\"obj\" kind=\"rigid\" material=\"plastic\" density=\"300\">"
                                        "<geom type=\"mesh\" file=\"" + mesh + ".obj\"/></body>"));
    SCOPED_TRACE(mesh);
    expectRestsStill(ode, "obj", 1.0);
  }
}

TEST_F(OdeBackend, CylindersAndMeshesRestOnEachOther) {
  // ODE's cylinder-trimesh collider is its least used one: standing and lying cylinders on a fixed
  // mesh, and a mesh on a fixed cylinder.
  const std::string box_mesh = R"(<body name="base" kind="fixed" material="wood"><geom type="mesh" file="cereal_box.obj"/></body>)";
  Ode standing(scene(box_mesh + R"(<body name="cyl" kind="rigid" material="wood" density="800" pos="0 0 0.17">
                                     <geom type="cylinder" radius="0.02" length="0.04"/></body>)"));
  expectRestsStill(standing, "cyl", 1.0);
  Ode lying(scene(box_mesh + R"(<body name="cyl" kind="rigid" material="wood" density="800" pos="0 0 0.17" rpy="1.5707963 0 0">
                                  <geom type="cylinder" radius="0.02" length="0.04"/></body>)"));
  expectRestsStill(lying, "cyl", 1.0);
  Ode on_cylinder(scene(R"(<body name="base" kind="fixed" material="wood" pos="0 0 0.05"><geom type="cylinder" radius="0.1" length="0.1"/></body>
    <body name="obj" kind="rigid" material="wood" density="300" pos="0 0 0.1"><geom type="mesh" file="cereal_box.obj"/></body>)"));
  expectRestsStill(on_cylinder, "obj", 1.0);
}

// A ramp tilted about a horizontal axis at 45 degrees to the world axes, so that its down-slope
// direction is diagonal to ODE's default friction-pyramid axes (where a pyramid would resist up
// to sqrt(2) mu N).
double slideOnDiagonalRamp(double tan_offset) {
  const double mu = 0.5, angle = std::atan(mu + tan_offset), yaw = kPi / 4;
  const Pose X_WR = makePose(Vec3::Zero(), Vec3(0, angle, yaw));
  const Vec3 p = X_WR * Vec3(0, 0, 0.03);
  const std::string rpy = "0 " + std::to_string(angle) + " " + std::to_string(yaw);
  Ode ode(scene(R"(<body name="ramp" kind="fixed" material="wood" rpy=")" + rpy + R"(">
        <geom type="box" size="1 1 0.1" pos="0 0 -0.05"/></body>
      <body name="block" kind="rigid" material="wood" density="600" pos=")" + std::to_string(p.x()) + " " +
                std::to_string(p.y()) + " " + std::to_string(p.z()) + "\" rpy=\"" + rpy + R"(">
        <geom type="box" size="0.06 0.06 0.06"/></body>)"));
  const Vec3 p0 = ode.state("block").X_WB.translation();
  ode.run(1.0);
  return (ode.state("block").X_WB.translation() - p0).norm();
}

TEST_F(OdeBackend, FrictionFollowsCoulombAlongADiagonalSlope) {
  EXPECT_LT(slideOnDiagonalRamp(-0.05), 0.002);
  EXPECT_GT(slideOnDiagonalRamp(0.05), 0.05);
}

TEST_F(OdeBackend, KinematicBodyCarriesAJointedRigidChild) {
  Ode ode(scene(R"(<gravity value="0 0 0"/>
    <body name="palm" kind="kinematic" pos="0 0 0.5"><geom type="cylinder" radius="0.03" length="0.02"/>
      <body name="finger" kind="rigid" pos="0 0 0.02" density="1000">
        <joint name="knuckle" type="revolute" axis="0 1 0" lower="-1" upper="1"/>
        <geom type="capsule" radius="0.01" length="0.06" pos="0 0 0.04"/>
      </body>
    </body>)"));
  const int palm = ode.body("palm");
  const double dt = ode.engine().config().dt;
  // Both already in the palm's motion (a sudden start would make the free finger spin); the
  // finger's origin is on the palm's spin axis.
  for (BodyState& s : ode.bodies()) s.V_WB = Twist{Vec3(0.2, 0, 0.1), Vec3(0, 0, 1.0)};
  ode.engine().setBodyStates(ode.bodies());
  for (int i = 0; i < 1000; ++i) {
    BodyState& t = ode.input().kinematic_target[palm];
    t = ode.bodies()[palm];
    t.X_WB.translation() += t.V_WB.linear * dt;
    t.X_WB.linear() = axisAngle(Vec3::UnitZ(), dt) * t.X_WB.linear();
    ode.step();
  }
  const Pose X_WJ = ode.state("palm").X_WB * makePose(Vec3(0, 0, 0.02));
  EXPECT_NEAR(ode.state("palm").X_WB.translation().x(), 0.2 * 1000 * dt, 1e-9);
  EXPECT_LT((ode.state("finger").X_WB.translation() - X_WJ.translation()).norm(), 1e-3);
  EXPECT_NEAR(ode.jointPosition("knuckle"), 0.0, 1e-3);
}

TEST_F(OdeBackend, RestitutionBouncesOnlyAboveTheThreshold) {
  auto rebound = [&](double drop_height) {
    Ode ode(scene(R"(<contact a="rubber" b="rubber" friction="1" restitution="0.8"/>
      <body name="floor" kind="fixed" material="rubber"><geom type="box" size="1 1 0.1" pos="0 0 -0.05"/></body>
      <body name="ball" kind="rigid" material="rubber" pos="0 0 )" + std::to_string(0.02 + drop_height) + R"("><geom type="sphere" radius="0.02"/></body>)"));
    double v_up = 0;
    for (int i = 0; i < 2000; ++i) {
      ode.step();
      v_up = std::max(v_up, ode.state("ball").V_WB.linear.z());
    }
    return v_up;
  };
  const double v_in = std::sqrt(2 * 9.81 * 0.2);
  EXPECT_NEAR(rebound(0.2), 0.8 * v_in, 0.1 * v_in);
  EXPECT_LT(rebound(0.0005), 0.02);  // impact ~0.1 m/s, under the 0.2 m/s threshold
}

std::string meshPile() {
  std::string xml = kTable;
  const char* objects[] = {"soda_can", "mug", "banana", "cereal_box"};
  for (int i = 0; i < 4; ++i)
    xml += "<include file=\"" + std::string(objects[i]) + ".xml\" pos=\"" + std::to_string(-0.15 + 0.1 * i) + " 0 " +
           std::to_string(0.01 * (i + 1)) + "\" rpy=\"0.2 0.1 0\"/>";
  return scene(xml);
}

std::vector<BodyState> runAlone(const SceneModelPtr& model, int steps) {
  Ode ode(model, PhysicsConfig{});
  ode.step(steps);
  return ode.bodies();
}

TEST_F(OdeBackend, EnginesInTwoThreadsMatchAnEngineRunAlone) {
  // Meshes in both threads (ODE's shared trimesh colliders), and meshes beside primitives only.
  const SceneModelPtr meshes = loadSceneString(meshPile(), "<test>", kObjects);
  const SceneModelPtr boxes = loadSceneString(scene(std::string(kTable) + R"(
    <body name="a" kind="rigid" density="500" pos="0 0 0.3" rpy="0.3 0.2 0.1"><geom type="box" size="0.05 0.07 0.03"/></body>
    <body name="b" kind="rigid" density="800" pos="0.01 0.02 0.5"><geom type="capsule" radius="0.02" length="0.05"/></body>)"));
  const std::vector<BodyState> mesh_alone = runAlone(meshes, 600), boxes_alone = runAlone(boxes, 600);
  for (const SceneModelPtr& other : {meshes, boxes}) {
    std::vector<BodyState> a, b;
    std::thread ta([&] { a = runAlone(meshes, 600); });
    std::thread tb([&] { b = runAlone(other, 600); });
    ta.join();
    tb.join();
    EXPECT_TRUE(identical(mesh_alone, a));
    EXPECT_TRUE(identical(other == meshes ? mesh_alone : boxes_alone, b));
  }
}

TEST_F(OdeBackend, InterleavedEnginesInOneThreadMatchAnEngineRunAlone) {
  // ODE's random generator is global; each engine must carry its own state of it.
  const SceneModelPtr model = loadSceneString(meshPile(), "<test>", kObjects);
  const std::vector<BodyState> alone = runAlone(model, 400);
  PhysicsConfig other_seed;
  other_seed.seed = 7;
  Ode a(model, PhysicsConfig{}), b(model, other_seed);
  for (int i = 0; i < 400; ++i) {
    a.step();
    b.step();
  }
  EXPECT_TRUE(identical(alone, a.bodies()));
}

TEST_F(OdeBackend, NonFiniteInputsPoisonOnlyTheirBodyAndNeverCrash) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Ode ode(scene(std::string(kTable) + R"(
    <body name="a" kind="rigid" density="500" pos="0 0 0.05"><geom type="box" size="0.1 0.1 0.1"/></body>
    <body name="b" kind="rigid" density="500" pos="0.3 0 0.05"><geom type="box" size="0.1 0.1 0.1"/></body>
    <body name="k" kind="kinematic" pos="-0.3 0 0.05"><geom type="box" size="0.1 0.1 0.1"/></body>)"));
  std::vector<BodyState> states = ode.bodies();
  states[ode.body("a")].X_WB.translation().x() = nan;
  ode.engine().setBodyStates(states);
  ode.input().force_W[ode.body("b")] = Vec3(nan, 0, 0);
  ode.input().kinematic_target[ode.body("k")].V_WB.angular = Vec3(0, std::numeric_limits<double>::infinity(), 0);
  ode.step(10);
  EXPECT_TRUE(std::isnan(ode.state("a").X_WB.translation().x()));
  EXPECT_TRUE(std::isnan(ode.state("b").V_WB.linear.x()));
  EXPECT_TRUE(std::isnan(ode.state("k").X_WB.translation().x()));
  EXPECT_TRUE(ode.state("table").X_WB.translation().allFinite());
  // Finite states bring them back.
  ode.input().force_W[ode.body("b")].setZero();
  ode.input().kinematic_target[ode.body("k")].V_WB.angular.setZero();
  ode.reset();
  ode.run(0.2);
  for (const char* name : {"a", "b", "k"}) EXPECT_TRUE(ode.state(name).X_WB.matrix().allFinite()) << name;
  EXPECT_NEAR(ode.state("a").X_WB.translation().z(), 0.05, 1e-3);
}

TEST_F(OdeBackend, HugeVelocitiesEndInNaNStatesNotACrash) {
  Ode ode(scene(std::string(kTable) + R"(<body name="a" kind="rigid" density="500" pos="0 0 0.05"><geom type="box" size="0.1 0.1 0.1"/></body>)"));
  ode.bodies()[ode.body("a")].V_WB.angular = Vec3(1e200, 0, 0);
  ode.engine().setBodyStates(ode.bodies());
  ode.step(3);
  EXPECT_FALSE(ode.state("a").X_WB.matrix().allFinite());
}

TEST_F(OdeBackend, ScenesOdeCannotRepresentAreInputErrorsNamingTheBody) {
  const SceneModelPtr good = loadSceneString(scene(std::string(kTable) + R"(
    <body name="crate" kind="rigid" density="500" pos="0 0 0.05"><geom name="shell" type="mesh" file="cereal_box.obj"/></body>)"),
                                             "<test>", kObjects);
  PhysicsConfig config;
  config.engine = "ode";
  auto massless = std::make_shared<SceneModel>(*good);
  massless->bodies[massless->body("crate")].mass.mass = 0;
  try {
    createPhysicsEngine(massless, config);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("crate"), std::string::npos) << e.what();
  }
  auto meshless = std::make_shared<SceneModel>(*good);
  std::get<MeshShape>(meshless->bodies[meshless->body("crate")].geometries[0].shape).mesh = std::make_shared<TriMesh>();
  try {
    createPhysicsEngine(meshless, config);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shell"), std::string::npos) << e.what();
  }
}

TEST_F(OdeBackend, ReportsItsCapabilities) {
  Ode ode(scene(kTable));
  const EngineCapabilities c = ode.engine().capabilities();
  EXPECT_TRUE(c.joint_limits && c.kinematic_bodies && c.contact_forces && c.deterministic);
  EXPECT_EQ(ode.engine().name(), "ode");
}

}  // namespace
}  // namespace graspsim
