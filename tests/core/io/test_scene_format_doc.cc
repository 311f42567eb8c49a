// The complete example in docs/scene-format.md must load: the documentation cannot go stale.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/io/scene_xml.h"

namespace graspsim {
namespace {

TEST(SceneFormatDoc, CompleteExampleLoadsAndHasWhatItShows) {
  std::ifstream in(std::string(GRASPSIM_ASSET_DIR) + "/../docs/scene-format.md");
  ASSERT_TRUE(in) << "docs/scene-format.md not found";
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const auto start = doc.find("```xml\n");
  ASSERT_NE(start, std::string::npos);
  const auto end = doc.find("```", start + 7);
  const std::string xml = doc.substr(start + 7, end - start - 7);
  SceneModelPtr m = loadSceneString(xml, "scene-format.md example");
  EXPECT_EQ(m->name, "example");
  EXPECT_EQ(m->devices.size(), 1u);
  EXPECT_EQ(m->devices[0].dofs.size(), 1u);   // the mirrored finger is coupled
  EXPECT_EQ(m->devices[0].joints.size(), 2u);
  EXPECT_EQ(m->sensors.size(), 2u);
  EXPECT_NEAR(m->bodies[m->body("sponge")].mass.mass, 30 * 0.1 * 0.06 * 0.06, 1e-12);
  EXPECT_NEAR(m->contact(m->findMaterial("foam"), m->findMaterial("rubber")).friction, 0.9, 0);
}

}  // namespace
}  // namespace graspsim
