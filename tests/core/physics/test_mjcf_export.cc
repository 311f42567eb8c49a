// The MJCF export round trip (core/physics/mjcf_writer.h, `graspsim export --mjcf`): the file
// written to disk, loaded by plain MuJoCo (mj_loadXML, meshes read from beside it), holds the
// scene's masses, inertias and joint limits, and a short simulation in plain MuJoCo (fingers of
// the SDH swinging under gravity into their stops, a box and a mesh object falling onto the
// table) agrees with graspsim's mujoco engine on the same scene. Plain MuJoCo is used here through
// the backend's runtime header (tests may include a backend's files, tests/layering).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <Eigen/Eigenvalues>

#include "core/physics/mjcf_writer.h"
#include "tests/core/io/temp_dir.h"
#include "tests/core/physics/engine_rig.h"

#ifdef GRASPSIM_TEST_MUJOCO_FILES
#include "core/physics/mujoco/mujoco_runtime.h"  // plain MuJoCo for the reading side
#endif

namespace graspsim {
namespace {

using test::EngineRig;

// The SDH on its side (fingers horizontal and their proximal and distal axes too, so gravity
// swings them down), a box, a mesh banana (concave: convex pieces) and a cereal box (convex: its
// mesh file) above the table.
std::string exportScene() {
  const std::string assets = GRASPSIM_ASSET_DIR;
  return test::scene(std::string(test::kTable) + R"(
    <frame name="mount" pos="0.3 0 0.3" rpy_deg="0 90 0"/>
    <include file=")" + assets + R"(/robots/sdh.xml" parent="mount"/>
    <body name="box" kind="rigid" material="wood" pos="-0.3 0 0.2" rpy="0.3 0.2 0.1">
      <geom type="box" size="0.05 0.06 0.07"/>
    </body>
    <include file=")" + assets + R"(/objects/banana.xml" pos="0 0.3 0.1"/>
    <include file=")" + assets + R"(/objects/cereal_box.xml" pos="0 -0.3 0.1"/>)");
}

class MjcfExport : public test::TempDir {
 protected:
  void SetUp() override {
    test::TempDir::SetUp();
    model_ = loadSceneString(exportScene(), "<test>", test::kObjects);
    path_ = (dir_ / "out" / "scene.xml").string();
    std::filesystem::create_directories(dir_ / "out");
    writeMjcfFiles(exportMjcf(*model_, PhysicsConfig{}), path_);
  }
  SceneModelPtr model_;
  std::string path_;
};

TEST_F(MjcfExport, MeshesAreWrittenBesideTheModelAndNamedRelatively) {
  const Mjcf mjcf = exportMjcf(*model_, PhysicsConfig{});
  ASSERT_EQ(mjcf.meshes.size(), 1u) << "the cereal box mesh; the banana's pieces are inline";
  const std::string banana_piece = "<geom name=\"" + mjGeomName(model_->body("banana"), 0, 0) + "\"";
  EXPECT_NE(mjcf.xml.find(banana_piece), std::string::npos) << "the concave banana should be written as convex pieces";
  for (const MjcfFile& f : mjcf.meshes) {
    EXPECT_EQ(f.name.find('/'), std::string::npos) << f.name;
    EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / f.name)) << f.name;
    EXPECT_NE(mjcf.xml.find("file=\"" + f.name + "\""), std::string::npos) << f.name;
  }
}

// A kinematic body carries degrees of freedom only if something can move it on its own: one on a
// floating frame is free (driven through its velocity; a mocap body in a file), one welded to a
// kinematic body is nested in it without joint, one welded to the world through frames is static.
TEST(MjcfLayout, LayoutMountsKinematicBodiesByHowTheyCanMove) {
  const SceneModelPtr model = loadSceneString(test::scene(R"(
    <body name="carrier" kind="kinematic" pos="0 0 0.5"><geom type="box" size="0.1 0.1 0.02"/>
      <body name="tool" kind="kinematic" pos="0 0 0.05"><geom type="sphere" radius="0.02"/></body>
    </body>
    <frame name="bracket_mount" pos="0.4 0 0.3" rpy_deg="0 90 0"/>
    <body name="bracket" kind="kinematic" parent="bracket_mount"><geom type="box" size="0.05 0.05 0.05"/></body>)"),
                                              "<test>");
  const MjLayout layout = planMujocoLayout(*model, PhysicsConfig{});
  const int carrier = model->body("carrier"), tool = model->body("tool"), bracket = model->body("bracket");
  EXPECT_EQ(layout.bodies[carrier].mount, MjMount::Free);
  EXPECT_EQ(layout.bodies[tool].mount, MjMount::Welded);
  EXPECT_EQ(layout.bodies[tool].parent, carrier);
  EXPECT_EQ(layout.bodies[bracket].mount, MjMount::Static);
  // The nested tool sits where the scene puts it: its MuJoCo frame in the carrier's.
  const Pose X_W_tool = layout.X_WB_zero[carrier] * layout.bodies[carrier].X_BC * layout.bodies[tool].X_PC;
  EXPECT_LT((X_W_tool.matrix() - layout.X_WB_zero[tool].matrix()).norm(), 1e-12);
  const Mjcf file = exportMjcf(*model, PhysicsConfig{});
  const size_t mocaps = [&] {
    size_t n = 0;
    for (size_t at = file.xml.find("mocap=\"true\""); at != std::string::npos; at = file.xml.find("mocap=\"true\"", at + 1)) ++n;
    return n;
  }();
  EXPECT_EQ(mocaps, 1u) << "only the carrier can move on its own";
}

TEST_F(MjcfExport, UnwritableDestinationIsAnInputErrorNamingTheFile) {
  const std::string bad = (dir_ / "missing_dir" / "scene.xml").string();
  try {
    writeMjcfFiles(exportMjcf(*model_, PhysicsConfig{}), bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing_dir"), std::string::npos) << e.what();
  }
}

#ifdef GRASPSIM_TEST_MUJOCO_FILES

MjModelPtr loadFromDisk(const std::string& path) {
  char error[1000] = "";
  const MujocoErrorScope errors;
  MjModelPtr m(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  EXPECT_TRUE(m) << error;
  return m;
}

int bodyId(const mjModel* m, int b) { return mj_name2id(m, mjOBJ_BODY, mjBodyName(b).c_str()); }

TEST_F(MjcfExport, PlainMujocoHoldsTheMassesInertiasAndLimits) {
  const MjModelPtr m = loadFromDisk(path_);
  ASSERT_TRUE(m);
  int rigid = 0, kinematic = 0;
  for (size_t b = 0; b < model_->bodies.size(); ++b) {
    const Body& body = model_->bodies[b];
    const int id = bodyId(m.get(), static_cast<int>(b));
    ASSERT_GE(id, 0) << body.name;
    if (body.kind == BodyKind::Kinematic) {
      // Here the hand hangs on a welded mount: nothing can move it, so it carries no degrees of
      // freedom (static, its thumb base nested in it). A kinematic body that could move (a
      // floating frame or a joint) would be a mocap body (test LayoutMountsKinematicBodiesByHowTheyCanMove).
      const int weld = m->body_weldid[id];
      EXPECT_EQ(m->body_mocapid[id], -1) << body.name << " is fixed by the scene, no mocap body";
      EXPECT_EQ(weld, 0) << body.name << " is fixed to the world by the scene";
      ++kinematic;
    }
    if (body.kind != BodyKind::Rigid) continue;
    ++rigid;
    EXPECT_NEAR(m->body_mass[id], body.mass.mass, 1e-12 * body.mass.mass) << body.name;
    // MuJoCo holds principal moments; graspsim the full inertia about the COM in body axes.
    Eigen::SelfAdjointEigenSolver<Mat3> eig(body.mass.inertia);
    std::vector<double> ours(eig.eigenvalues().data(), eig.eigenvalues().data() + 3);
    std::vector<double> theirs(m->body_inertia + 3 * id, m->body_inertia + 3 * id + 3);
    std::sort(ours.begin(), ours.end());
    std::sort(theirs.begin(), theirs.end());
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(theirs[k], ours[k], 1e-9 * ours[2]) << body.name;
  }
  EXPECT_EQ(rigid, 11);     // 6 finger links, 2 rotating finger bases, the box, the banana and the box of cereal
  EXPECT_EQ(kinematic, 2);  // the palm and the thumb base
  int limited = 0;
  for (size_t j = 0; j < model_->joints.size(); ++j) {
    const int id = mj_name2id(m.get(), mjOBJ_JOINT, mjJointName(static_cast<int>(j)).c_str());
    ASSERT_GE(id, 0) << model_->joints[j].name;
    ASSERT_TRUE(m->jnt_limited[id]) << model_->joints[j].name;
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * id], model_->joints[j].limits.lower) << model_->joints[j].name;
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * id + 1], model_->joints[j].limits.upper) << model_->joints[j].name;
    ++limited;
  }
  EXPECT_EQ(limited, 8);
  // The knuckle's mirror is geared to the knuckle: q_mirror = offset + gain q_knuckle.
  ASSERT_EQ(m->neq, 1);
  EXPECT_EQ(m->eq_type[0], mjEQ_JOINT);
  const Joint& mirror = model_->joints[model_->joint("sdh_knuckle_mirror")];
  EXPECT_EQ(m->eq_obj1id[0], mj_name2id(m.get(), mjOBJ_JOINT, mjJointName(model_->joint("sdh_knuckle_mirror")).c_str()));
  EXPECT_EQ(m->eq_obj2id[0], mj_name2id(m.get(), mjOBJ_JOINT, mjJointName(mirror.mimic).c_str()));
  EXPECT_EQ(m->eq_data[0 * mjNEQDATA + 0], mirror.offset);
  EXPECT_EQ(m->eq_data[0 * mjNEQDATA + 1], mirror.gain);
}

// MuJoCo 2.2 gives a mesh with faces its hull graph (support points by hill climbing) only when
// a geom using it has a contype or conaffinity; without one every support query scans all of the
// mesh's vertices. Contacts still come only from the explicit pairs: no geom has a conaffinity,
// so no two geoms pass MuJoCo's own filter.
TEST_F(MjcfExport, EveryCollisionMeshHasItsHullGraphAndNoGeomCollidesOnItsOwn) {
  const MjModelPtr m = loadMujocoModel(writeMjcf(*model_, PhysicsConfig{}, planMujocoLayout(*model_, PhysicsConfig{}),
                                                 MjcfTarget::Engine),
                                       *model_);
  ASSERT_TRUE(m);
  ASSERT_GE(m->nmesh, 2) << "the cereal box's file and the banana's pieces";
  int meshes = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    EXPECT_EQ(m->geom_conaffinity[g], 0) << "geom " << g;
    if (m->geom_type[g] != mjGEOM_MESH) continue;
    ++meshes;
    EXPECT_GE(m->mesh_graphadr[m->geom_dataid[g]], 0) << "geom " << g << " has no hull graph";
  }
  EXPECT_GE(meshes, 2);
}

// How far plain MuJoCo's state is from the engine's: COM positions of the rigid bodies, joint
// positions.
struct Disagreement {
  double com = 0, angle = 0;  // [m], [rad]
  std::string body, joint;    // where it is largest
  double swing = 0;           // [rad] largest joint angle reached in plain MuJoCo
  double coupling = 0;        // [rad] largest |q - (gain q_mimic + offset)| in plain MuJoCo
};

Disagreement compare(const SceneModel& model, const mjModel* m, mjData* d, const EngineRig& rig) {
  mj_kinematics(m, d);  // mj_step leaves body positions at the start of the step
  Disagreement out;
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (body.kind != BodyKind::Rigid) continue;
    const int id = bodyId(m, static_cast<int>(b));
    const Vec3 ours = rig.state(body.name).X_WB * body.mass.com;
    const double difference = (ours - Vec3(d->xipos[3 * id], d->xipos[3 * id + 1], d->xipos[3 * id + 2])).norm();
    if (difference > out.com) out.com = difference, out.body = body.name;
  }
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const int id = mj_name2id(m, mjOBJ_JOINT, mjJointName(static_cast<int>(j)).c_str());
    const double theirs = d->qpos[m->jnt_qposadr[id]];
    const double difference = std::abs(rig.jointPosition(model.joints[j].name) - theirs);
    if (difference > out.angle) out.angle = difference, out.joint = model.joints[j].name;
    out.swing = std::max(out.swing, std::abs(theirs));
    const Joint& joint = model.joints[j];
    if (joint.mimic < 0) continue;
    const int master = mj_name2id(m, mjOBJ_JOINT, mjJointName(joint.mimic).c_str());
    out.coupling = std::max(out.coupling, std::abs(theirs - (joint.gain * d->qpos[m->jnt_qposadr[master]] + joint.offset)));
  }
  return out;
}

TEST_F(MjcfExport, PlainMujocoSimulatesWhatTheMujocoEngineSimulates) {
  GRASPSIM_SKIP_UNLESS_ENGINE("mujoco");
  const MjModelPtr m = loadFromDisk(path_);
  ASSERT_TRUE(m);
  const MujocoErrorScope errors;
  std::unique_ptr<mjData, MjDataDeleter> d(mj_makeData(m.get()));
  EngineRig rig("mujoco", model_, PhysicsConfig{});
  auto run = [&](int steps) {
    for (int i = 0; i < steps; ++i) mj_step(m.get(), d.get());
    rig.step(steps);
    return compare(*model_, m.get(), d.get(), rig);
  };
  // 0.15 s of free swing and fall: the two models are the same here (the hand's kinematic bodies
  // are fixed by its welded mount: static in both); the difference shows in the 7th significant
  // digit at most.
  const Disagreement swing = run(300);
  EXPECT_GT(swing.swing, 1.0) << "[rad] the fingers should have swung under gravity";
  EXPECT_LT(swing.com, 1e-6) << "[m] largest COM difference, of " << swing.body;
  EXPECT_LT(swing.angle, 1e-5) << "[rad] largest joint angle difference, of " << swing.joint;
  EXPECT_LT(swing.coupling, 1e-3) << "[rad] the file's knuckle gear should hold in plain MuJoCo";
  // Then the fingers reach their stops and the objects hit the table: impacts amplify it, but
  // the two stay within a millimetre and a few milliradians.
  const Disagreement impact = run(100);
  const double fallen = 0.2 - rig.state("box").X_WB.translation().z();
  EXPECT_GT(fallen, 0.1) << "[m] the box should have fallen onto the table";
  EXPECT_LT(impact.com, 1e-3) << "[m] largest COM difference, of " << impact.body;
  EXPECT_LT(impact.angle, 5e-3) << "[rad] largest joint angle difference, of " << impact.joint;
  for (const auto& [t, x] : {std::pair{0.15, swing}, std::pair{0.2, impact}})
    std::printf("after %.2f s: COM within %.3g m (%s), joints within %.3g rad (%s), swing %.3g rad, coupling within %.3g rad\n",
                t, x.com, x.body.c_str(), x.angle, x.joint.c_str(), x.swing, x.coupling);
}

#endif

}  // namespace
}  // namespace graspsim
