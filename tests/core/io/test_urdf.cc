// URDF import and export (core/io/urdf_import.h, urdf_export.h, docs/export-import.md): the
// committed URDF versions of the SDH and the LWA3 load to the same model as their scene XML
// (bodies, kinds, joints, limits, couplings, masses, inertias, frames, kinematics at several
// joint configurations), whether loaded directly or included in a scene; malformed URDFs are
// errors naming file and line.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "core/io/scene_xml.h"
#include "core/io/urdf_export.h"
#include "core/io/urdf_import.h"
#include "core/kinematics/forward.h"
#include "core/scene/state.h"
#include "tests/core/io/temp_dir.h"

namespace graspsim {
namespace {

const std::string kRobots = std::string(GRASPSIM_ASSET_DIR) + "/robots";

double maxDifference(const Pose& a, const Pose& b) { return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff(); }

void expectSameBodies(const SceneModel& xml, const SceneModel& urdf) {
  ASSERT_EQ(xml.bodies.size(), urdf.bodies.size());
  EXPECT_EQ(xml.frames.size(), urdf.frames.size());
  for (const Body& a : xml.bodies) {
    SCOPED_TRACE(a.name);
    const Body& b = urdf.bodies[urdf.body(a.name)];
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(xml.materials[a.material].name, urdf.materials[b.material].name);
    const int pa = xml.parentBody(xml.body(a.name)), pb = urdf.parentBody(urdf.body(a.name));
    EXPECT_EQ(pa < 0 ? "" : xml.bodies[pa].name, pb < 0 ? "" : urdf.bodies[pb].name);
    EXPECT_NEAR(a.mass.mass, b.mass.mass, 1e-12);
    EXPECT_LT((a.mass.com - b.mass.com).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((a.mass.inertia - b.mass.inertia).cwiseAbs().maxCoeff(), 1e-12);
  }
}

void expectSameJoints(const SceneModel& xml, const SceneModel& urdf) {
  ASSERT_EQ(xml.joints.size(), urdf.joints.size());
  for (const Joint& a : xml.joints) {
    SCOPED_TRACE(a.name);
    const Joint& b = urdf.joints[urdf.joint(a.name)];
    EXPECT_EQ(a.type, b.type);
    EXPECT_LT((a.axis - b.axis).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_DOUBLE_EQ(a.limits.lower, b.limits.lower);
    EXPECT_DOUBLE_EQ(a.limits.upper, b.limits.upper);
    EXPECT_DOUBLE_EQ(a.limits.velocity, b.limits.velocity);
    EXPECT_DOUBLE_EQ(a.limits.acceleration, b.limits.acceleration);
    EXPECT_DOUBLE_EQ(a.limits.effort, b.limits.effort);
    EXPECT_EQ(a.mimic < 0 ? "" : xml.joints[a.mimic].name, b.mimic < 0 ? "" : urdf.joints[b.mimic].name);
    EXPECT_DOUBLE_EQ(a.gain, b.gain);
    EXPECT_DOUBLE_EQ(a.offset, b.offset);
  }
  ASSERT_EQ(xml.devices.size(), 1u);
  ASSERT_EQ(urdf.devices.size(), 1u);
  EXPECT_EQ(xml.devices[0].name, urdf.devices[0].name);
  EXPECT_EQ(xml.devices[0].dofs.size(), urdf.devices[0].dofs.size());
}

// Every frame of `xml` (bodies' and named ones) at the same world pose in `urdf`, at the zero
// configuration and at random ones within the limits (joints matched by name).
double largestFrameDifference(const SceneModel& xml, const SceneModel& urdf, int configurations) {
  std::mt19937 rng(7);
  SimState a = makeInitialState(xml), b = makeInitialState(urdf);
  double worst = 0;
  for (int c = 0; c < configurations; ++c) {
    for (size_t j = 0; j < xml.joints.size(); ++j) {
      const JointLimits& l = xml.joints[j].limits;
      const double q = c == 0 ? 0.0 : std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
      a.q[j] = q;
      b.q[urdf.joint(xml.joints[j].name)] = q;
    }
    forwardKinematics(xml, a);
    forwardKinematics(urdf, b);
    for (size_t f = 1; f < xml.frames.size(); ++f) {
      const int g = urdf.frame(xml.frames[f].name);
      EXPECT_GE(g, 0) << xml.frames[f].name;
      if (g >= 0) worst = std::max(worst, maxDifference(a.X_WF[f], b.X_WF[g]));
    }
  }
  return worst;
}

class RobotUrdf : public ::testing::TestWithParam<const char*> {};

TEST_P(RobotUrdf, LoadsToTheSameModelAsTheSceneXml) {
  const SceneModelPtr xml = loadScene(kRobots + "/" + GetParam() + ".xml");
  const SceneModelPtr urdf = loadScene(kRobots + "/urdf/" + GetParam() + ".urdf");
  expectSameBodies(*xml, *urdf);
  expectSameJoints(*xml, *urdf);
  const double worst = largestFrameDifference(*xml, *urdf, 5);
  EXPECT_LT(worst, 1e-9);
  RecordProperty("largest_frame_difference", ::testing::PrintToString(worst));
}

TEST_P(RobotUrdf, IncludedInASceneMountsLikeTheSceneXml) {
  auto scene = [](const std::string& file) {
    return "<graspsim><frame name=\"mount\" pos=\"0.1 -0.2 0.5\" rpy=\"0.3 2.9 -1\"/><include file=\"" + file +
           "\" parent=\"mount\"/></graspsim>";
  };
  const SceneModelPtr xml = loadSceneString(scene(kRobots + "/" + GetParam() + ".xml"));
  const SceneModelPtr urdf = loadSceneString(scene(kRobots + "/urdf/" + GetParam() + ".urdf"));
  expectSameBodies(*xml, *urdf);
  EXPECT_LT(largestFrameDifference(*xml, *urdf, 3), 1e-9);
}

// The committed URDFs are what `graspsim export --urdf` writes today, so they cannot go stale.
TEST_P(RobotUrdf, CommittedFileIsTheExportOfTheSceneXml) {
  std::ifstream in(kRobots + "/urdf/" + GetParam() + ".urdf");
  std::stringstream committed;
  committed << in.rdbuf();
  EXPECT_EQ(exportUrdf(*loadScene(kRobots + "/" + GetParam() + ".xml")).xml, committed.str())
      << "regenerate with: graspsim export assets/robots/" << GetParam() << ".xml --urdf assets/robots/urdf/" << GetParam() << ".urdf";
}

INSTANTIATE_TEST_SUITE_P(Bundled, RobotUrdf, ::testing::Values("sdh", "lwa3"));

class UrdfImport : public test::TempDir {
 protected:
  // The InputError text of converting `urdf` written as bad.urdf ("" when none).
  std::string errorOf(const std::string& urdf) {
    const std::string path = write("bad.urdf", urdf);
    try {
      loadScene(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

constexpr const char* kInertia = R"(<inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/>)";

TEST_F(UrdfImport, MapsJointsGeometryMaterialsAndInertialFrames) {
  write("tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string path = write("robot.urdf", std::string(R"(<robot name="r">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="base"><visual><geometry><box size="0.1 0.2 0.3"/></geometry><material name="red"/></visual>
    <collision><geometry><box size="0.1 0.2 0.3"/></geometry></collision></link>
  <link name="wheel"><inertial><origin xyz="0 0 0.1" rpy="0 0 1.5707963267948966"/><mass value="2"/>
    <inertia ixx="0.02" iyy="0.03" izz="0.04" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><cylinder radius="0.05" length="0.02"/></geometry></collision></link>
  <link name="slider"><inertial><mass value="1"/>)") + kInertia + R"(</inertial>
    <collision><origin xyz="0 0 0.2"/><geometry><mesh filename="tet.obj" scale="0.1 0.2 0.3"/></geometry></collision>
    <graspsim material="rubber"/></link>
  <link name="twin"><inertial><mass value="1"/>)" + kInertia + R"(</inertial><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
  <joint name="spin" type="continuous"><parent link="base"/><child link="wheel"/><axis xyz="0 1 0"/></joint>
  <joint name="push" type="prismatic"><origin xyz="0.3 0 0"/><parent link="base"/><child link="slider"/>
    <limit lower="-0.1" upper="0.2" effort="30" velocity="0.5"/><graspsim acceleration="3"/></joint>
  <joint name="follow" type="prismatic"><origin xyz="-0.3 0 0"/><parent link="base"/><child link="twin"/>
    <limit lower="-0.2" upper="0.4" effort="30" velocity="0.5"/><mimic joint="push" multiplier="2" offset="0.01"/></joint>
</robot>)");
  const SceneModelPtr m = loadScene(path);
  const Body& base = m->bodies[m->body("base")];
  EXPECT_EQ(base.kind, BodyKind::Kinematic);
  ASSERT_EQ(base.geometries.size(), 1u);
  EXPECT_FLOAT_EQ(base.geometries[0].color.r, 1.0f);
  EXPECT_FLOAT_EQ(base.geometries[0].color.g, 0.0f);
  const Body& wheel = m->bodies[m->body("wheel")];
  EXPECT_EQ(wheel.kind, BodyKind::Rigid);
  // The inertial frame turned 90 degrees about z: its x and y moments swap in body axes.
  EXPECT_NEAR(wheel.mass.inertia(0, 0), 0.03, 1e-15);
  EXPECT_NEAR(wheel.mass.inertia(1, 1), 0.02, 1e-15);
  EXPECT_NEAR(wheel.mass.com.z(), 0.1, 1e-15);
  const Joint& spin = m->joints[m->joint("spin")];
  EXPECT_EQ(spin.type, JointType::Revolute);
  EXPECT_DOUBLE_EQ(spin.limits.upper, kPi);
  const Joint& push = m->joints[m->joint("push")];
  EXPECT_EQ(push.type, JointType::Prismatic);
  EXPECT_DOUBLE_EQ(push.limits.lower, -0.1);
  EXPECT_DOUBLE_EQ(push.limits.velocity, 0.5);
  EXPECT_DOUBLE_EQ(push.limits.effort, 30);
  EXPECT_DOUBLE_EQ(push.limits.acceleration, 3);
  const Joint& follow = m->joints[m->joint("follow")];
  EXPECT_EQ(follow.mimic, m->joint("push"));
  EXPECT_DOUBLE_EQ(follow.gain, 2);
  EXPECT_DOUBLE_EQ(follow.offset, 0.01);
  const Body& slider = m->bodies[m->body("slider")];
  EXPECT_EQ(m->materials[slider.material].name, "rubber");
  const auto* mesh = std::get_if<MeshShape>(&slider.geometries.at(0).shape);
  ASSERT_NE(mesh, nullptr);
  double top = 0;
  for (const Vec3& v : mesh->mesh->vertices) top = std::max(top, v.z());
  EXPECT_NEAR(top, 0.3, 1e-12);  // the scale's z
  EXPECT_NEAR(slider.geometries[0].X_BG.translation().z(), 0.2, 1e-15);
}

TEST_F(UrdfImport, RelocatedMeshPathsStayTheSameFile) {
  const std::string urdf = R"(<robot name="r"><link name="base"><collision><geometry><mesh filename="meshes/a.stl"/></geometry></collision></link></robot>)";
  const std::string xml = urdfToSceneXml(urdf, (dir_ / "robots" / "r.urdf").string(), (dir_ / "out" / "deep").string());
  EXPECT_NE(xml.find("file=\"../../robots/meshes/a.stl\""), std::string::npos) << xml;
}

TEST_F(UrdfImport, MeshesOutsideTheAllowedDirectoriesAreRefused) {
  const std::string outside = std::string(GRASPSIM_ASSET_DIR) + "/../tests/integration/meshes/wedge_mm.stl";
  const std::string message = errorOf(R"(<robot name="r"><link name="base"><collision><geometry>
    <mesh filename=")" + outside + R"("/></geometry></collision></link></robot>)");
  EXPECT_NE(message.find("outside the directories"), std::string::npos) << message;
}

TEST_F(UrdfImport, ErrorsNameFileAndLine) {
  const std::string head = "<robot name=\"r\">\n<link name=\"base\"/>\n";
  auto expect = [&](const std::string& body, const std::string& where, const std::string& what) {
    const std::string message = errorOf(head + body + "</robot>\n");
    EXPECT_NE(message.find("bad.urdf:" + where), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  };
  expect("<joint name=\"j\" type=\"fixed\">\n<parent link=\"nobody\"/><child link=\"base\"/></joint>\n", "3:",
         "parent link 'nobody' is not a link");
  expect("<link name=\"a\"><inertial><mass value=\"0\"/></inertial></link>\n", "3:", "mass must be > 0");
  expect("<link name=\"a\"/>\n<joint name=\"j\" type=\"fixed\"><origin rpy=\"0 inf 0\"/><parent link=\"base\"/><child link=\"a\"/></joint>\n",
         "4:", "'inf' is not a finite number");
  expect("<link name=\"a\"/>\n<joint name=\"j\" type=\"floating\"><parent link=\"base\"/><child link=\"a\"/></joint>\n", "4:",
         "type 'floating' is not one graspsim has");
  expect("<link name=\"a\"/>\n<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/></joint>\n", "4:",
         "needs <limit");
  expect("<link name=\"a\"/>\n", "1:", "2 root links ('a', 'base')");
  expect("<link name=\"base\"/>\n", "3:", "link 'base' is defined twice");
  expect("<link name=\"a\"><graspsim colour=\"red\"/></link>\n<joint name=\"j\" type=\"fixed\"><parent link=\"base\"/><child link=\"a\"/></joint>\n",
         "3:", "<graspsim> attribute 'colour' is not known inside <link>");
  expect("<link name=\"a\">\n", "", "malformed XML");
}

}  // namespace
}  // namespace graspsim
