// The committed object files load through the real scene loader (XML + assimp mesh import) and
// give the body the mass, colour and frame the generator reports, so the two cannot disagree.
#include <gtest/gtest.h>

#include <filesystem>

#include "assets/generator/objects.h"
#include "core/io/scene_xml.h"

namespace graspsim::objectgen {
namespace {

namespace fs = std::filesystem;

const fs::path kObjectDir = fs::path(GRASPSIM_ASSET_DIR) / "objects";

TEST(ObjectScenes, EveryObjectLoadsWithItsGeneratedMass) {
  for (const ObjectRecipe& object : makeObjectDatabase()) {
    SCOPED_TRACE(object.name);
    SceneModelPtr model;
    ASSERT_NO_THROW(model = loadScene((kObjectDir / (object.name + ".xml")).string()));
    const int index = model->findBody(object.name);
    ASSERT_GE(index, 0);
    const Body& body = model->bodies[index];
    EXPECT_EQ(body.kind, BodyKind::Rigid);
    ASSERT_EQ(body.geometries.size(), object.meshes.size());
    for (const Geometry& geom : body.geometries) {
      EXPECT_NEAR(geom.color.r, object.color.x(), 1e-6);
      EXPECT_NEAR(geom.color.g, object.color.y(), 1e-6);
      EXPECT_NEAR(geom.color.b, object.color.z(), 1e-6);
    }
    const ObjectSummary summary = summarize(object);
    EXPECT_NEAR(body.mass.mass, summary.mass, 1e-6 * summary.mass);
    // Centre of mass on the body's z axis, inside its height.
    EXPECT_NEAR(body.mass.com.x(), 0.0, 1e-5);
    EXPECT_NEAR(body.mass.com.y(), 0.0, 1e-5);
    EXPECT_GT(body.mass.com.z(), 0.0);
    EXPECT_LT(body.mass.com.z(), summary.bounds.max().z());
  }
}

}  // namespace
}  // namespace graspsim::objectgen
