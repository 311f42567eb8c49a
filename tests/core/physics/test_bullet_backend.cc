// Bullet backend specifics: frame conversions, joint sign conventions and limits, contact
// conventions and forces, per-pair materials, the friction cone, kinematic bodies, meshes (convex,
// concave, concave against concave), determinism across instances, resets and threads, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "tests/core/physics/engine_rig.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

using test::EngineRig;
using test::identical;
using test::kNoGravity;
using test::kObjects;
using test::kTable;
using test::scene;

// A Bullet engine on an inline scene (test/engine_rig.h).
class Bullet : public EngineRig {
 public:
  explicit Bullet(const std::string& xml, PhysicsConfig config = {}, const std::string& base = kObjects)
      : EngineRig("bullet", xml, config, base) {}
  Bullet(SceneModelPtr model, PhysicsConfig config) : EngineRig("bullet", std::move(model), config) {}
};

class BulletBackend : public ::testing::Test {
 protected:
  void SetUp() override { GRASPSIM_SKIP_UNLESS_ENGINE("bullet"); }
};

// [SECTION] body frames and stepping ------------------------------------------------------------

// (Body-frame round trips and the free-spinning skew body: test_engine_physics.cc, every engine.)

TEST_F(BulletBackend, OneStepIsExactlyOneSemiImplicitEulerStepOfDt) {
  PhysicsConfig config;
  config.dt = 0.001;
  Bullet bt(scene(R"(<body name="ball" kind="rigid" density="1000" pos="0 0 1"><geom type="sphere" radius="0.02"/></body>)"),
            config);
  bt.step();
  EXPECT_DOUBLE_EQ(bt.state("ball").V_WB.linear.z(), -9.81 * 0.001);
  EXPECT_DOUBLE_EQ(bt.state("ball").X_WB.translation().z(), 1.0 - 9.81 * 0.001 * 0.001);
}

TEST_F(BulletBackend, AppliedWrenchesActForOneStepOnly) {
  PhysicsConfig config;
  config.dt = 0.001;
  Bullet bt(scene(std::string(kNoGravity) + R"(<body name="box" kind="rigid" pos="0 0 1">
      <inertial mass="2" inertia="0.01 0.02 0.03"/><geom type="box" size="0.1 0.1 0.1"/></body>)"),
            config);
  bt.input().force_W[0] = Vec3(4, 0, 0);
  bt.input().torque_W[0] = Vec3(0, 0, 0.03);
  bt.step();
  bt.input().clearWrenches();
  bt.step(3);
  EXPECT_NEAR(bt.state("box").V_WB.linear.x(), 4.0 / 2 * 0.001, 1e-15);
  EXPECT_NEAR(bt.state("box").V_WB.angular.z(), 0.03 / 0.03 * 0.001, 1e-15);
}

// [SECTION] joints -----------------------------------------------------------------------------

using test::kChain;  // (joint signs and limits on it: test_engine_physics.cc, every engine)

TEST_F(BulletBackend, PositiveJointEffortMovesTheJointPositive) {
  Bullet bt(scene(std::string(kNoGravity) + kChain));
  bt.input().torque_W[bt.body("free_hinge")] = 0.01 * bt.jointAxis("world_hinge");
  bt.input().force_W[bt.body("slider")] = 0.05 * bt.jointAxis("slide");
  bt.run(0.05);
  EXPECT_GT(bt.jointVelocity("world_hinge"), 0.01);
  EXPECT_GT(bt.jointVelocity("slide"), 0.01);
  EXPECT_GT(bt.jointPosition("world_hinge"), 0.0);
  EXPECT_GT(bt.jointPosition("slide"), 0.0);
}

TEST_F(BulletBackend, RigidBodiesHingedOrWeldedToAMovingKinematicBodyFollowIt) {
  // A kinematic hub spinning about z and drifting: the hinged paddle turns with it (its axis is
  // radial, so no torque is needed), the welded block rides along.
  Bullet bt(scene(std::string(kNoGravity) + R"(<body name="hub" kind="kinematic" pos="0 0 0.5"><geom type="cylinder" radius="0.02" length="0.02"/>
      <body name="paddle" kind="rigid" pos="0.05 0 0" density="500">
        <joint name="pitch" type="revolute" axis="1 0 0" lower="-3" upper="3"/>
        <geom type="box" size="0.04 0.01 0.03"/>
      </body>
      <body name="block" kind="rigid" pos="-0.05 0 0" density="500"><geom type="box" size="0.02 0.02 0.02"/></body>
    </body>)"));
  const Pose X_HP0 = bt.state("hub").X_WB.inverse() * bt.state("paddle").X_WB;
  const Pose X_HB0 = bt.state("hub").X_WB.inverse() * bt.state("block").X_WB;
  Twist v;
  v.linear = Vec3(0.05, 0, 0.02);
  v.angular = Vec3(0, 0, 2.0);
  bt.moveKinematic("hub", v);
  bt.run(0.5);
  const Pose X_HP = bt.state("hub").X_WB.inverse() * bt.state("paddle").X_WB;
  const Pose X_HB = bt.state("hub").X_WB.inverse() * bt.state("block").X_WB;
  EXPECT_LT((X_HP.translation() - X_HP0.translation()).norm(), 2e-4);
  EXPECT_LT((X_HB.translation() - X_HB0.translation()).norm(), 2e-4);
  EXPECT_LT(rotationDistance(X_HB.linear(), X_HB0.linear()), 2e-3);
  EXPECT_NEAR(bt.jointPosition("pitch"), 0.0, 2e-3);
  // The kinematic body is exactly where its targets put it, with their velocity.
  EXPECT_NEAR(bt.state("hub").X_WB.translation().x(), 0.05 * 0.5, 1e-12);
  EXPECT_LT((bt.state("hub").V_WB.angular - v.angular).norm(), 1e-15);
}

// [SECTION] contacts ---------------------------------------------------------------------------

const char* kBox = R"(<body name="box" kind="rigid" material="wood" density="500" pos="0 0 0.02">
  <geom type="box" size="0.1 0.1 0.04"/>
</body>)";

TEST_F(BulletBackend, ContactNormalsPointFromAToBWhicheverBodyComesFirst) {
  for (const bool table_first : {true, false}) {
    Bullet bt(scene(table_first ? std::string(kTable) + kBox : std::string(kBox) + kTable));
    bt.run(0.5);
    const ContactList contacts = bt.contacts();
    ASSERT_GE(contacts.size(), 3u);
    for (const Contact& c : contacts) {
      const bool box_is_b = c.body_b == bt.body("box");
      EXPECT_TRUE(box_is_b || c.body_a == bt.body("box"));
      EXPECT_NEAR(c.n_W.z(), box_is_b ? 1.0 : -1.0, 1e-6);
      EXPECT_NEAR(c.n_W.norm(), 1.0, 1e-12);
      EXPECT_NEAR(c.friction_W.dot(c.n_W), 0.0, 1e-9);
      EXPECT_GE(c.depth, 0.0);
      EXPECT_EQ(c.geom_a, 0);
      EXPECT_EQ(c.geom_b, 0);
      EXPECT_NEAR(c.p_W.z(), 0.0, 1e-3);
    }
    const Vec3 f = bt.contactForceOn("box");
    const double weight = bt.mass("box") * 9.81;
    EXPECT_NEAR(f.z(), weight, 0.01 * weight);
    EXPECT_LT(f.head<2>().norm(), 1e-3 * weight);
  }
}

TEST_F(BulletBackend, ContactsAreSpringsOfTheConfiguredStiffness) {
  // At rest each contact carries k * depth, so the depths add up to weight / k.
  for (const double k : {1e4, 1e5}) {
    PhysicsConfig config;
    config.contact.stiffness = k;
    Bullet bt(scene(std::string(kTable) + kBox), config);
    bt.run(0.5);
    double k_depth = 0;
    for (const Contact& c : bt.contacts()) {
      EXPECT_NEAR(c.normal_force, k * c.depth, 1e-3 * bt.mass("box") * 9.81);
      k_depth += k * c.depth;
    }
    EXPECT_NEAR(k_depth, bt.mass("box") * 9.81, 0.02 * bt.mass("box") * 9.81) << "k " << k;
  }
}

TEST_F(BulletBackend, SlidingFrictionStaysInsideTheCircularConeAndOpposesTheSlip) {
  // Pushed diagonally (45 degrees to every Bullet axis) with 1.5 mu m g: the friction is mu N
  // against the motion, never more (a per-axis pyramid would allow sqrt(2) mu N), so a = 0.5 mu g.
  Bullet bt(scene(std::string(kTable) + kBox));
  bt.run(0.2);
  const double mu = 0.5, m = bt.mass("box"), g = 9.81;
  const Vec3 dir = Vec3(1, 1, 0).normalized();
  bt.input().force_W[bt.body("box")] = 1.5 * mu * m * g * dir;
  const double v0 = bt.state("box").V_WB.linear.dot(dir);
  double max_ratio = 0;
  for (int i = 0; i < 300; ++i) {
    bt.step();
    for (const Contact& c : bt.contacts()) {
      if (c.normal_force <= 0) continue;
      max_ratio = std::max(max_ratio, c.friction_W.norm() / c.normal_force);
      const Vec3 on_box = c.body_b == bt.body("box") ? c.friction_W : Vec3(-c.friction_W);
      if (i > 10) {
        EXPECT_LT(on_box.normalized().dot(dir), -0.999);
      }
    }
  }
  EXPECT_LE(max_ratio, mu * (1 + 1e-9));
  EXPECT_GT(max_ratio, mu * (1 - 1e-6));  // it slides, so the friction is saturated
  const double a = (bt.state("box").V_WB.linear.dot(dir) - v0) / (300 * bt.engine().config().dt);
  EXPECT_NEAR(a, 0.5 * mu * g, 0.02 * mu * g);
}

const char* kMaterials = R"(<material name="ice" density="900"/><material name="grip" density="900"/>
  <contact a="ice" b="ice" friction="0.05"/><contact a="grip" b="grip" friction="0.05"/>
  <contact a="ice" b="grip" friction="0.9"/>)";

// A ramp at tan = 0.8 of `ramp` material, with a block whose bottom pad (geometry 1) is of
// `pad` material and whose body (and top geometry) is ice.
std::string rampScene(const std::string& ramp, const std::string& pad) {
  const double angle = std::atan(0.8);
  return scene(std::string(kMaterials) + R"(<body name="ramp" kind="fixed" material=")" + ramp + R"(" rpy="0 )" +
               std::to_string(angle) + R"( 0"><geom type="box" size="1 0.5 0.1" pos="0 0 -0.05"/></body>
    <body name="block" kind="rigid" material="ice" pos=")" +
               std::to_string(0.03 * std::sin(angle)) + " 0 " + std::to_string(0.03 * std::cos(angle)) + R"(" rpy="0 )" +
               std::to_string(angle) + R"( 0">
      <geom name="top" type="box" size="0.06 0.06 0.05" pos="0 0 0.005"/>
      <geom name="pad" type="box" size="0.06 0.06 0.01" pos="0 0 -0.025" material=")" +
               pad + R"("/>
    </body>)");
}

TEST_F(BulletBackend, FrictionComesFromTheMaterialPairOfTheTouchingGeometries) {
  // ice-grip is 0.9 although ice-ice and grip-grip are 0.05: a per-material rule (product, mean,
  // min) would let every one of these slide.
  struct Case {
    std::string ramp, pad;
    bool sticks;
  };
  for (const Case& k : {Case{"grip", "ice", true}, Case{"ice", "grip", true}, Case{"ice", "ice", false},
                        Case{"grip", "grip", false}}) {
    Bullet bt(rampScene(k.ramp, k.pad));
    const Vec3 p0 = bt.state("block").X_WB.translation();
    bt.run(0.5);
    const double moved = (bt.state("block").X_WB.translation() - p0).norm();
    if (k.sticks) EXPECT_LT(moved, 0.002) << k.ramp << " / " << k.pad;
    else EXPECT_GT(moved, 0.05) << k.ramp << " / " << k.pad;
    for (const Contact& c : bt.contacts()) EXPECT_EQ(c.body_b == bt.body("block") ? c.geom_b : c.geom_a, 1);  // the pad
  }
}

TEST_F(BulletBackend, RestitutionBouncesAboveTheThresholdOnly) {
  const std::string xml = scene(std::string(kTable) + R"(<material name="bouncy"/>
    <contact a="bouncy" b="wood" friction="0.5" restitution="0.8"/>
    <body name="ball" kind="rigid" material="bouncy" density="1000" pos="0 0 0.12"><geom type="sphere" radius="0.02"/></body>)");
  for (const double threshold : {0.2, 10.0}) {
    PhysicsConfig config;
    config.contact.restitution_threshold = threshold;
    Bullet bt(xml, config);
    double peak = 0;
    bool landed = false;
    for (int i = 0; i < 1600; ++i) {
      bt.step();
      const double z = bt.state("ball").X_WB.translation().z() - 0.02;
      landed = landed || z < 0.001;
      if (landed) peak = std::max(peak, z);
    }
    if (threshold < 1) {
      EXPECT_GT(peak, 0.6 * 0.8 * 0.8 * 0.1);  // e^2 h, with the soft contact eating some
      EXPECT_LT(peak, 1.05 * 0.8 * 0.8 * 0.1);
    } else {
      EXPECT_LT(peak, 0.002);
    }
  }
}

TEST_F(BulletBackend, MaxContactsPerPairCapsEachGeometryPair) {
  PhysicsConfig config;
  config.contact.max_contacts_per_pair = 2;
  Bullet bt(scene(std::string(kTable) + kBox), config);
  bt.run(0.3);
  std::map<std::tuple<int, int, int, int>, int> per_pair;
  for (const Contact& c : bt.contacts()) ++per_pair[{c.body_a, c.geom_a, c.body_b, c.geom_b}];
  ASSERT_FALSE(per_pair.empty());
  for (const auto& [pair, n] : per_pair) EXPECT_LE(n, 2);
}

TEST_F(BulletBackend, NoContactsBetweenJointNeighboursOrBetweenNonRigidBodies) {
  // The link overlaps its parent and the fixed post overlaps the kinematic plate: no contacts.
  Bullet bt(scene(std::string(kNoGravity) + R"(<body name="post" kind="fixed"><geom type="box" size="0.1 0.1 0.1"/></body>
    <body name="plate" kind="kinematic" pos="0 0 0.04"><geom type="box" size="0.2 0.2 0.02"/>
      <body name="link" kind="rigid" pos="0.1 0 0.01" density="500">
        <joint name="j" type="revolute" axis="0 1 0" lower="-1" upper="1"/>
        <geom type="box" size="0.05 0.05 0.05"/>
      </body>
    </body>)"));
  bt.step(5);
  EXPECT_TRUE(bt.contacts().empty());
}

// [SECTION] meshes -----------------------------------------------------------------------------

// A U-shaped channel (concave, closed) as an OBJ: width 3u along x, height 2u along z, depth 3u
// along y, with a 1u x 1u channel along y in the top middle.
std::string writeChannelObj(const fs::path& dir, double u) {
  const double xz[8][2] = {{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};  // counter-clockwise
  std::ofstream out(dir / "channel.obj");
  out.precision(17);
  for (int side = 0; side < 2; ++side)
    for (const auto& p : xz) out << "v " << (p[0] - 1.5) * u << " " << (side - 0.5) * 3 * u << " " << p[1] * u << "\n";
  const int cap[6][3] = {{0, 1, 4}, {0, 4, 5}, {1, 2, 3}, {1, 3, 4}, {0, 5, 6}, {0, 6, 7}};
  for (const auto& t : cap) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";       // y = -1.5u, outward -y
  for (const auto& t : cap) out << "f " << t[0] + 9 << " " << t[2] + 9 << " " << t[1] + 9 << "\n";       // y = +1.5u, outward +y
  for (int i = 0; i < 8; ++i) {
    const int a = i + 1, b = (i + 1) % 8 + 1;  // front edge a -> b; back copies +8
    out << "f " << a << " " << b + 8 << " " << b << "\n" << "f " << a << " " << a + 8 << " " << b + 8 << "\n";
  }
  return (dir / "channel.obj").string();
}

class BulletMeshes : public BulletBackend {
 protected:
  void SetUp() override {
    BulletBackend::SetUp();
    dir_ = fs::temp_directory_path() / ("graspsim_bullet_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    writeChannelObj(dir_, 0.02);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(BulletMeshes, ChannelMeshIsAClosedConsistentSolid) {
  const auto model = loadSceneString(scene(R"(<body name="u" kind="rigid" density="500"><geom type="mesh" file="channel.obj"/></body>)"),
                                     "<test>", dir_.string());
  const TriMesh& mesh = *std::get<MeshShape>(model->bodies[0].geometries[0].shape).mesh;
  EXPECT_TRUE(analyzeTopology(mesh).closed());
  EXPECT_TRUE(analyzeTopology(mesh).consistentlyOriented());
  const double volume = (6 - 1) * 3 * std::pow(0.02, 3);
  EXPECT_NEAR(solidProperties(mesh).volume, volume, 1e-6 * volume);  // assimp reads OBJ in float
}

TEST_F(BulletBackend, MeshObjectsRestOnTheTableOnTheirTrueSurface) {
  // block: convex (a polytope); cup and mug: concave (their hull against the table).
  for (const std::string object : {"block", "cup", "mug", "soda_can"}) {
    Bullet bt(scene(std::string(kTable) + R"(<include file=")" + object + R"(.xml"/>)"));
    EXPECT_NEAR(bt.lowestMeshPoint(object), 0.0, 1e-9) << object;  // authored standing on z = 0
    bt.run(1.0);
    const Pose X1 = bt.state(object).X_WB;
    bt.run(0.5);
    const Pose& X2 = bt.state(object).X_WB;
    EXPECT_LT((X2.translation() - X1.translation()).norm(), 1e-4) << object;
    EXPECT_LT(rotationDistance(X2.linear(), X1.linear()), 2e-3) << object;
    // Sunk by the contact spring only (weight / (n k), well under 0.1 mm), never through.
    EXPECT_LT(bt.lowestMeshPoint(object), 0.0) << object;
    EXPECT_GT(bt.lowestMeshPoint(object), -1e-4) << object;
    const double weight = bt.mass(object) * 9.81;
    EXPECT_NEAR(bt.contactForceOn(object).z(), weight, 0.05 * weight) << object;
  }
}

TEST_F(BulletMeshes, ConcaveMeshesKeepTheirHollows) {
  // A cube dropped into the channel of a rigid U lands on the channel floor (z = 1u), not on the
  // U's convex hull (z = 2u).
  Bullet bt(scene(std::string(kTable) + R"(<body name="u" kind="rigid" material="wood" density="500"><geom type="mesh" file="channel.obj"/></body>
      <body name="cube" kind="rigid" material="wood" density="500" pos="0 0 0.06"><geom type="box" size="0.015 0.015 0.015"/></body>)"),
            PhysicsConfig{}, dir_.string());
  bt.run(1.0);
  EXPECT_NEAR(bt.state("cube").X_WB.translation().z(), 0.02 + 0.0075, 5e-4);
  EXPECT_NEAR(bt.lowestMeshPoint("u"), 0.0, 1e-4);
}

TEST_F(BulletMeshes, TwoConcaveRigidMeshesCollide) {
  // Bullet has no triangle-BVH pair test; these two get GImpact and must not fall through.
  Bullet bt(scene(std::string(kTable) + R"(<body name="u1" kind="rigid" material="wood" density="500"><geom type="mesh" file="channel.obj"/></body>
      <body name="u2" kind="rigid" material="wood" density="500" pos="0 0 0.05" rpy="0 0 1.5707963"><geom type="mesh" file="channel.obj"/></body>)"),
            PhysicsConfig{}, dir_.string());
  bt.run(1.0);
  EXPECT_GT(bt.lowestMeshPoint("u2"), 0.04 - 1e-3);  // on top of u1's posts
  EXPECT_NEAR(bt.lowestMeshPoint("u1"), 0.0, 1e-3);
}

TEST_F(BulletBackend, ParallelGripperLiftsABoxWithoutSlipping) {
  // Kinematic base, two prismatic rubber fingers squeezed with 4 N each by a PD force, lifting a
  // plastic box at 5 cm/s: friction (0.7, per contact pair), the cone, joints on a moving kinematic
  // body and contact forces all together.
  Bullet bt(scene(std::string(kTable) + R"(<body name="box" kind="rigid" material="plastic" density="800" pos="0 0 0.025"><geom type="box" size="0.05 0.05 0.05"/></body>
    <body name="base" kind="kinematic" pos="0 0 0.09"><geom type="box" size="0.16 0.03 0.02"/>
      <body name="left" kind="rigid" material="rubber" pos="-0.035 0 -0.045" mass="0.05">
        <joint name="left_slide" type="prismatic" axis="1 0 0" lower="-0.02" upper="0.02"/>
        <geom type="box" size="0.01 0.03 0.08"/>
      </body>
      <body name="right" kind="rigid" material="rubber" pos="0.035 0 -0.045" mass="0.05">
        <joint name="right_slide" type="prismatic" axis="-1 0 0" lower="-0.02" upper="0.02"/>
        <geom type="box" size="0.01 0.03 0.08"/>
      </body>
    </body>)"));
  auto squeeze = [&] {
    for (const char* j : {"left_slide", "right_slide"}) {
      const double f = std::clamp(200 * (0.02 - bt.jointPosition(j)) - 5 * bt.jointVelocity(j), -4.0, 4.0);
      bt.input().force_W[bt.attachment(j).child_body] = f * bt.jointAxis(j);
    }
  };
  for (int i = 0; i < 600; ++i) {
    squeeze();
    bt.step();
  }
  const Vec3 p0 = bt.state("box").X_WB.translation() - bt.state("base").X_WB.translation();
  Twist up;
  up.linear = Vec3(0, 0, 0.05);
  bt.moveKinematic("base", up);
  for (int i = 0; i < 2000; ++i) {
    squeeze();
    bt.step();
    for (const Contact& c : bt.contacts()) {
      const double mu = bt.model().contact(bt.model().bodies[c.body_a].material, bt.model().bodies[c.body_b].material).friction;
      EXPECT_LE(c.friction_W.norm(), mu * c.normal_force * (1 + 1e-9) + 1e-12);
    }
  }
  const Vec3 p1 = bt.state("box").X_WB.translation() - bt.state("base").X_WB.translation();
  EXPECT_GT(bt.state("box").X_WB.translation().z(), 0.025 + 0.045);
  EXPECT_LT((p1 - p0).norm(), 0.002);  // slip in the fingers
}

// Two paddles squeeze a 0.1 kg plastic box standing on the table for 0.3 s, then rise at 5 cm/s
// for 1 s with the base: with mu N (rubber on plastic, 0.7 x several N per side) far above m g,
// friction must carry the box up with them. While they hold it at rest, how its weight is shared
// between them and the table is statically indeterminate, but they must not press it down into
// the table (nor the table carry more than the weight).
struct SqueezeLift {
  double rise = 0;
  double slip = 0;
  double hold_vertical_force = 0;  // [N] paddles on the box, mean over the last 0.1 s of the hold
  double hold_table_force = 0;     // [N] table on the box, same
};

template <class Squeeze>
SqueezeLift squeezeAndLift(Bullet& bt, const std::vector<std::string>& movers, Squeeze squeeze) {
  const int box = bt.body("box"), table = bt.body("table");
  auto forces = [&](double& paddles_z, double& table_z) {
    paddles_z = table_z = 0;
    for (const Contact& c : bt.contacts()) {
      if (c.body_a != box && c.body_b != box) continue;
      const double on_box = c.body_b == box ? c.force_on_b().z() : -c.force_on_b().z();
      (c.body_a == table || c.body_b == table ? table_z : paddles_z) += on_box;
    }
  };
  SqueezeLift r;
  const int hold = 600, average = 200;  // steps of 0.5 ms
  for (int i = 0; i < hold; ++i) {
    squeeze();
    bt.step();
    if (i >= hold - average) {
      double p = 0, t = 0;
      forces(p, t);
      r.hold_vertical_force += p / average;
      r.hold_table_force += t / average;
    }
  }
  const Vec3 z0 = bt.state("box").X_WB.translation();
  const Vec3 p0 = z0 - bt.state("base").X_WB.translation();
  Twist up;
  up.linear = Vec3(0, 0, 0.05);
  for (const std::string& m : movers) bt.moveKinematic(m, up);
  for (int i = 0; i < 2000; ++i) {
    squeeze();
    bt.step();
  }
  const Vec3 p1 = bt.state("box").X_WB.translation() - bt.state("base").X_WB.translation();
  r.rise = bt.state("box").X_WB.translation().z() - z0.z();
  r.slip = (p1 - p0).norm();
  return r;
}

void expectLiftedWithoutSlip(const SqueezeLift& r, double weight) {
  EXPECT_GT(r.rise, 0.045);   // of the base's 0.05 m
  EXPECT_LT(r.slip, 0.002);   // relative to the base
  EXPECT_GT(r.hold_vertical_force, -0.1 * weight);  // not pressed into the table
  EXPECT_LT(r.hold_vertical_force, 1.1 * weight);   // nor lifted off it
  EXPECT_LT(r.hold_table_force, 1.1 * weight);
  EXPECT_GT(r.hold_table_force, -1e-9);
}

const char* kSqueezedBox = R"(<body name="box" kind="rigid" material="plastic" density="800" pos="0 0 0.025"><geom type="box" size="0.05 0.05 0.05"/></body>)";

TEST_F(BulletBackend, KinematicPaddlesPressingABoxLiftIt) {
  // Both paddles overlap the box by 0.1 mm: the contact springs squeeze it (k depth per point).
  Bullet bt(scene(std::string(kTable) + kSqueezedBox + R"(
    <body name="base" kind="kinematic" pos="0 0 0.09"><geom type="box" size="0.02 0.02 0.02" pos="0 0 0.04"/></body>
    <body name="left" kind="kinematic" material="rubber" pos="-0.0299 0 0.045"><geom type="box" size="0.01 0.03 0.07"/></body>
    <body name="right" kind="kinematic" material="rubber" pos="0.0299 0 0.045"><geom type="box" size="0.01 0.03 0.07"/></body>)"));
  const SqueezeLift r = squeezeAndLift(bt, {"base", "left", "right"}, [] {});
  expectLiftedWithoutSlip(r, bt.mass("box") * 9.81);
}

TEST_F(BulletBackend, HingedPaddlesSqueezedByJointTorquesLiftABox) {
  // Rigid rubber paddles hinged to a kinematic base (their pivots 10 cm above the grip, off their
  // centres of mass, as fingers are), closed by joint torques applied as body torques like the
  // simulator does. Each step's torque impulse must be seen by the friction rows as by the joint
  // and normal rows: else the friction answers a slip that is not there and, saturated, holds the
  // box down into the table (and lets it go on the lift).
  Bullet bt(scene(std::string(kTable) + kSqueezedBox + R"(
    <body name="base" kind="kinematic" pos="0 0 0.16"><geom type="box" size="0.12 0.04 0.02"/>
      <body name="left" kind="rigid" material="rubber" pos="-0.03 0 -0.02" mass="0.05">
        <joint name="left_hinge" type="revolute" axis="0 -1 0" lower="-1" upper="1"/>
        <geom type="box" size="0.01 0.03 0.12" pos="0 0 -0.06"/>
      </body>
      <body name="right" kind="rigid" material="rubber" pos="0.03 0 -0.02" mass="0.05">
        <joint name="right_hinge" type="revolute" axis="0 1 0" lower="-1" upper="1"/>
        <geom type="box" size="0.01 0.03 0.12" pos="0 0 -0.06"/>
      </body>
    </body>)"));
  auto squeeze = [&] {
    for (const char* j : {"left_hinge", "right_hinge"}) {
      const double tau = std::clamp(20 * (0.2 - bt.jointPosition(j)) - 0.02 * bt.jointVelocity(j), -0.5, 0.5);
      bt.input().torque_W[bt.attachment(j).child_body] = tau * bt.jointAxis(j);
    }
  };
  const SqueezeLift r = squeezeAndLift(bt, {"base"}, squeeze);
  expectLiftedWithoutSlip(r, bt.mass("box") * 9.81);
}

// [SECTION] determinism and bad input ----------------------------------------------------------

const char* kPile = R"(<body name="a" kind="rigid" density="500" pos="0 0 0.3" rpy="0.3 0.2 0.1"><geom type="box" size="0.05 0.07 0.03"/></body>
  <body name="b" kind="rigid" density="800" pos="0.01 0.02 0.5"><geom type="capsule" radius="0.02" length="0.05"/></body>
  <body name="c" kind="rigid" density="300" pos="-0.02 0 0.7"><geom type="sphere" radius="0.03"/></body>)";

std::vector<BodyState> runPile(double seconds) {
  Bullet bt(scene(std::string(kTable) + kPile + R"(<include file="cup.xml" pos="0.15 0 0"/>)"));
  bt.run(seconds);
  return bt.bodies();
}

TEST_F(BulletBackend, TeleportingStartsOverExactlyLikeAFreshEngine) {
  const std::string xml = scene(std::string(kTable) + kPile + R"(<include file="cup.xml" pos="0.15 0 0"/>
    <include file="block.xml" pos="-0.15 0 0.002" rpy="0 0.05 0.3"/>)");
  Bullet a(xml);
  const std::vector<BodyState> start = a.bodies();
  a.run(0.4);  // contacts, warm starts, broadphase pairs
  a.bodies() = start;
  a.engine().setBodyStates(start);
  a.run(0.6);
  Bullet b(xml);
  b.run(0.6);
  EXPECT_TRUE(identical(a.bodies(), b.bodies()));
}

TEST_F(BulletBackend, TwoEnginesInTwoThreadsGiveTheSameBitsAsOneAlone) {
  const std::vector<BodyState> alone = runPile(0.5);
  std::vector<BodyState> t1, t2;
  std::thread first([&] { t1 = runPile(0.5); });
  std::thread second([&] { t2 = runPile(0.5); });
  first.join();
  second.join();
  EXPECT_TRUE(identical(alone, t1));
  EXPECT_TRUE(identical(alone, t2));
}

TEST_F(BulletBackend, NonFiniteInputsDoNotCrashAndShowInTheStates) {
  Bullet bt(scene(std::string(kTable) + kPile));
  bt.input().force_W[bt.body("a")] = Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  bt.step(10);
  EXPECT_FALSE(bt.state("a").X_WB.matrix().allFinite() && bt.state("a").V_WB.linear.allFinite());
  ContactList contacts;
  bt.engine().getContacts(contacts);
  // A teleport back to finite states recovers.
  bt.input().clearWrenches();
  Bullet fresh(scene(std::string(kTable) + kPile));
  bt.engine().setBodyStates(fresh.bodies());
  bt.step(10);
  EXPECT_TRUE(bt.state("a").X_WB.matrix().allFinite());
}

TEST_F(BulletBackend, BodiesItCannotSimulateAreInputErrorsNamingThem) {
  auto model = std::make_shared<SceneModel>(*loadSceneString(scene(std::string(kTable) + kBox)));
  model->bodies[model->body("box")].mass.mass = 0;
  PhysicsConfig config;
  config.engine = "bullet";
  try {
    createPhysicsEngine(model, config);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'box'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspsim
