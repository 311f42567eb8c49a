// The trial's object scene: database objects and friction overrides resolve to the intended
// contact table (the frictionless-grasp acceptance check depends on it).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "core/common/error.h"
#include "core/io/scene_xml.h"
#include "grasp/trial/object_scene.h"

namespace graspsim {
namespace {

ObjectSource databaseObject(const std::string& name) {
  ObjectSource s;
  s.name = name;
  return s;
}

int materialOfBody(const SceneModel& m, const std::string& body) { return m.bodies[m.body(body)].material; }

// The friction of the object with the body `other` (its default material).
double objectFrictionWith(const ObjectScene& s, const std::string& other) {
  const SceneModel& m = *s.model;
  return m.contact(m.bodies[s.object_body].material, materialOfBody(m, other)).friction;
}

std::string firstBodyOfKind(const SceneModel& m, BodyKind kind, const std::string& except) {
  for (const Body& b : m.bodies)
    if (b.kind == kind && b.name != except) return b.name;
  return "";
}

TEST(ObjectScene, GripFrictionOverridesOnlyTheRobotPairs) {
  ObjectSource plain = databaseObject("block");
  const ObjectScene base = buildObjectScene(GRASPSIM_ASSET_DIR, plain);
  const std::string table = firstBodyOfKind(*base.model, BodyKind::Fixed, "");
  const std::string link = firstBodyOfKind(*base.model, BodyKind::Rigid, "block");  // a finger link
  ASSERT_FALSE(table.empty());
  ASSERT_FALSE(link.empty());
  const double mu_table = objectFrictionWith(base, table);
  ASSERT_GT(objectFrictionWith(base, link), 0.0);

  ObjectSource grip = plain;
  grip.grip_friction = 0.0;
  const ObjectScene s = buildObjectScene(GRASPSIM_ASSET_DIR, grip);
  EXPECT_EQ(objectFrictionWith(s, link), 0.0);
  EXPECT_EQ(objectFrictionWith(s, table), mu_table);
  EXPECT_DOUBLE_EQ(s.model->bodies[s.object_body].mass.mass, base.model->bodies[base.object_body].mass.mass);

  ObjectSource all = plain;
  all.friction = 0.2;
  const ObjectScene t = buildObjectScene(GRASPSIM_ASSET_DIR, all);
  EXPECT_EQ(objectFrictionWith(t, link), 0.2);
  EXPECT_EQ(objectFrictionWith(t, table), 0.2);

  all.grip_friction = 0.7;
  const ObjectScene u = buildObjectScene(GRASPSIM_ASSET_DIR, all);
  EXPECT_EQ(objectFrictionWith(u, link), 0.7);
  EXPECT_EQ(objectFrictionWith(u, table), 0.2);
}

TEST(ObjectScene, BadFrictionIsNamed) {
  ObjectSource s = databaseObject("block");
  s.grip_friction = -1;
  try {
    buildObjectScene(GRASPSIM_ASSET_DIR, s);
    FAIL() << "accepted a negative friction";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--grip-friction"), std::string::npos) << e.what();
  }
  s.grip_friction = std::nan("");
  s.friction = INFINITY;
  EXPECT_THROW(buildObjectScene(GRASPSIM_ASSET_DIR, s), InputError);
}

TEST(ObjectScene, UnknownObjectListsTheDatabase) {
  try {
    buildObjectScene(GRASPSIM_ASSET_DIR, databaseObject("unicorn"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("block"), std::string::npos) << e.what();
  }
}

TEST(ObjectScene, AMeshTrialsSceneFileReadsOnlyBesideItselfAndFromTheAssets) {
  // A --mesh file may be anywhere; the scene file written for the trial (read back by the report
  // and the viewer with the default allowed directories) must not point there.
  namespace fs = std::filesystem;
  const fs::path elsewhere = fs::temp_directory_path() / ("graspsim_mesh_src_" + std::to_string(::getpid()));
  const fs::path trial_dir = fs::temp_directory_path() / ("graspsim_mesh_trial_" + std::to_string(::getpid()));
  fs::create_directories(elsewhere);
  fs::create_directories(trial_dir);
  fs::copy_file(fs::path(GRASPSIM_ASSET_DIR) / "objects/block.obj", elsewhere / "block.obj",
                fs::copy_options::overwrite_existing);
  ObjectSource mesh;
  mesh.mesh = (elsewhere / "block.obj").string();
  const ObjectScene built = buildObjectScene(GRASPSIM_ASSET_DIR, mesh);
  writeObjectSceneFile(built, GRASPSIM_ASSET_DIR, (trial_dir / "scene.xml").string());
  EXPECT_TRUE(fs::is_regular_file(trial_dir / "object_mesh.obj"));
  const SceneModelPtr reread = loadScene((trial_dir / "scene.xml").string());
  const Body& a = built.model->bodies[built.object_body];
  const Body& b = reread->bodies[reread->body("object")];
  EXPECT_NEAR(b.mass.mass, a.mass.mass, 1e-12 * a.mass.mass);
  fs::remove_all(elsewhere);
  fs::remove_all(trial_dir);
}

}  // namespace
}  // namespace graspsim
