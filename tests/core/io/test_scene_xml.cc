// Strict scene loading: every malformed input class is an InputError naming file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/scene_xml.h"
#include "core/scene/state.h"
#include "tests/core/io/temp_dir.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

// Loads `xml` and returns the error text ("" if it loaded and compiled).
std::string loadError(const std::string& xml, const std::string& dir = ".") {
  try {
    loadSceneString(xml, "test.xml", dir);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

std::string wrap(const std::string& inner) { return "<graspsim>\n" + inner + "\n</graspsim>\n"; }

const char* kBox = R"(<body name="box" kind="rigid" density="500" pos="0 0 0.05">
  <geom type="box" size="0.1 0.1 0.1" color="1 0 0"/>
</body>)";

TEST(SceneXml, LoadsMinimalScene) {
  auto model = loadSceneString(wrap(kBox));
  ASSERT_EQ(model->bodies.size(), 1u);
  const Body& b = model->bodies[0];
  EXPECT_EQ(b.kind, BodyKind::Rigid);
  EXPECT_NEAR(b.mass.mass, 0.5, 1e-12);
  EXPECT_NEAR(b.mass.inertia(0, 0), 0.5 * (0.01 + 0.01) / 12, 1e-12);
  EXPECT_EQ(model->frames[b.frame].motion, FrameMotion::Floating);
  EXPECT_NEAR(model->frames[b.frame].X_PF.translation().z(), 0.05, 1e-15);
}

struct BadCase {
  const char* label;
  std::string xml;
  int line;              // expected line in the message
  const char* fragment;  // expected part of the message
};

class BadScene : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScene, ReportsFileLineAndReason) {
  const BadCase& c = GetParam();
  const std::string err = loadError(c.xml);
  ASSERT_FALSE(err.empty()) << c.label << ": expected an error";
  EXPECT_NE(err.find("test.xml:" + std::to_string(c.line) + ":"), std::string::npos) << c.label << ": " << err;
  EXPECT_NE(err.find(c.fragment), std::string::npos) << c.label << ": " << err;
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, BadScene,
    ::testing::Values(
        BadCase{"unclosed", "<graspsim>\n<body name='a' kind='rigid'>\n</graspsim>", 3, "malformed XML"},
        BadCase{"wrong root", "<scene/>", 1, "root element must be <graspsim>"},
        BadCase{"unknown element", wrap("<bogus/>"), 2, "unknown element <bogus>"},
        BadCase{"unknown attribute", wrap("<body name='a' kind='fixed' colour='red'/>"), 2, "unknown attribute 'colour'"},
        BadCase{"nan", wrap("<body name='a' kind='rigid' density='nan'><geom type='sphere' radius='0.1'/></body>"), 2,
                "must be finite"},
        BadCase{"comma decimal", wrap("<body name='a' kind='rigid' density='1,2'><geom type='sphere' radius='0.1'/></body>"),
                2, "expected a number"},
        BadCase{"trailing junk", wrap("<body name='a' kind='fixed'>\n<geom type='sphere' radius='0.1m'/></body>"), 3,
                "expected a number"},
        BadCase{"vector length", wrap("<body name='a' kind='fixed' pos='1 2'/>"), 2, "expected 3 numbers"},
        BadCase{"zero mass", wrap("<body name='a' kind='rigid'>\n<inertial mass='0' inertia='1 1 1'/>\n"
                                  "<geom type='sphere' radius='0.1'/></body>"), 3, "mass must be > 0"},
        BadCase{"inertia not PD", wrap("<body name='a' kind='rigid'>\n<inertial mass='1' inertia='1 -1 1'/></body>"), 3,
                "not positive definite"},
        BadCase{"inertia triangle", wrap("<body name='a' kind='rigid'>\n<inertial mass='1' inertia='1 1 5'/></body>"), 3,
                "triangle inequality"},
        BadCase{"zero size box", wrap("<body name='a' kind='fixed'>\n<geom type='box' size='0 1 1'/></body>"), 3,
                "size must be > 0"},
        BadCase{"negative radius", wrap("<body name='a' kind='fixed'>\n<geom type='sphere' radius='-1'/></body>"), 3,
                "radius must be > 0"},
        BadCase{"negative friction", wrap("<contact a='rubber' b='wood' friction='-0.1'/>"), 2, "friction must be >= 0"},
        BadCase{"unknown material", wrap("<body name='a' kind='fixed' material='cheese'/>"), 2, "unknown material 'cheese'"},
        BadCase{"duplicate name", wrap("<body name='a' kind='fixed'/>\n<body name='a' kind='fixed'/>"), 3,
                "duplicate frame/body name 'a'"},
        BadCase{"dangling parent", wrap("<body name='a' kind='fixed' parent='nowhere'/>"), 2, "unknown parent 'nowhere'"},
        BadCase{"dangling mimic", wrap("<body name='a' kind='kinematic'>\n<joint name='j' type='revolute' lower='0' "
                                       "upper='1' mimic='ghost'/></body>"), 3, "mimics unknown joint 'ghost'"},
        BadCase{"limits reversed", wrap("<body name='a' kind='kinematic'>\n<joint name='j' type='revolute' lower='1' "
                                        "upper='0'/></body>"), 3, "lower <= upper"},
        BadCase{"bad kind", wrap("<body name='a' kind='wobbly'/>"), 2, "is not one of: fixed, kinematic, rigid"},
        BadCase{"rigid without mass", wrap("<body name='a' kind='rigid'>\n<geom type='sphere' radius='0.1'/></body>"), 2,
                "needs <inertial>, a density"},
        BadCase{"doctype", "<?xml version='1.0'?>\n<!DOCTYPE graspsim [<!ENTITY x 'y'>]>\n<graspsim/>", 2, "DOCTYPE"},
        BadCase{"stray text", wrap("<body name='a' kind='fixed'>hello</body>"), 2, "unexpected text"},
        BadCase{"camera without focal", wrap("<sensor name='c' kind='camera' width='10' height='10'/>"), 2,
                "needs attribute 'fx'"},
        BadCase{"tactile on world", wrap("<sensor name='t' kind='tactile'/>"), 2, "must be mounted on a body"},
        BadCase{"mesh extension", wrap("<body name='a' kind='fixed'>\n<geom type='mesh' file='x.exe'/></body>"), 3,
                "unsupported format '.exe'"},
        BadCase{"missing mesh", wrap("<body name='a' kind='fixed'>\n<geom type='mesh' file='nope.stl'/></body>"), 3,
                "no such file"},
        BadCase{"fixed on moving", wrap("<body name='a' kind='kinematic'>\n<body name='b' kind='fixed'/></body>"), 3,
                "attached to a moving frame"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string n = info.param.label;
      for (char& ch : n)
        if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

TEST(SceneXml, ReportsAllErrorsOfAFileAtOnce) {
  const std::string err = loadError(wrap("<body name='a' kind='fixed' pos='x 0 0'/>\n<bogus/>\n<body name='b' kind='nope'/>"));
  EXPECT_NE(err.find("test.xml:2:"), std::string::npos) << err;
  EXPECT_NE(err.find("test.xml:3:"), std::string::npos) << err;
  EXPECT_NE(err.find("test.xml:4:"), std::string::npos) << err;
}

using test::TempDir;
using SceneXmlFiles = TempDir;

TEST_F(SceneXmlFiles, IncludeAttachesAndOffsets) {
  write("parts/arm.xml", wrap("<body name='link' kind='kinematic' pos='0 0 1'>\n<frame name='tip' pos='0 0 0.5'/></body>"));
  write("parts/hand.xml", wrap("<body name='palm' kind='kinematic' pos='0 0 0.1'/>"));
  const std::string top = write("scene.xml", wrap("<include file='parts/arm.xml' pos='1 0 0'/>\n"
                                                  "<include file='parts/hand.xml' parent='tip' rpy_deg='0 0 90'/>"));
  auto model = loadScene(top);
  SimState s = makeInitialState(*model);
  const Pose& X_WP = s.X_WF[model->frame("palm")];
  EXPECT_TRUE(X_WP.translation().isApprox(Vec3(1, 0, 1.6), 1e-12)) << X_WP.translation().transpose();
  EXPECT_NEAR(rpyFromRotation(X_WP.linear()).z(), kPi / 2, 1e-12);
}

TEST_F(SceneXmlFiles, IncludeCycleIsAnError) {
  write("a.xml", wrap("<include file='b.xml'/>"));
  write("b.xml", wrap("<include file='a.xml'/>"));
  try {
    loadScene((dir_ / "a.xml").string());
    FAIL() << "expected an include cycle error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("include cycle"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("b.xml:2:"), std::string::npos) << e.what();
  }
}

TEST_F(SceneXmlFiles, ErrorsInIncludedFileNameThatFile) {
  write("part.xml", wrap("\n\n<body name='x' kind='fixed' pos='1 1 nan'/>"));
  const std::string top = write("top.xml", wrap("<include file='part.xml'/>"));
  try {
    loadScene(top);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("part.xml:4:"), std::string::npos) << e.what();
  }
}

TEST_F(SceneXmlFiles, MeshPathsResolveRelativeToTheirFile) {
  // A unit cube as ASCII STL (per-face vertices: the importer must weld them to close the mesh).
  const char* stl = R"(solid cube
facet normal 0 0 -1 outer loop vertex 0 0 0 vertex 0 1 0 vertex 1 1 0 endloop endfacet
facet normal 0 0 -1 outer loop vertex 0 0 0 vertex 1 1 0 vertex 1 0 0 endloop endfacet
facet normal 0 0 1 outer loop vertex 0 0 1 vertex 1 0 1 vertex 1 1 1 endloop endfacet
facet normal 0 0 1 outer loop vertex 0 0 1 vertex 1 1 1 vertex 0 1 1 endloop endfacet
facet normal 0 -1 0 outer loop vertex 0 0 0 vertex 1 0 0 vertex 1 0 1 endloop endfacet
facet normal 0 -1 0 outer loop vertex 0 0 0 vertex 1 0 1 vertex 0 0 1 endloop endfacet
facet normal 0 1 0 outer loop vertex 0 1 0 vertex 0 1 1 vertex 1 1 1 endloop endfacet
facet normal 0 1 0 outer loop vertex 0 1 0 vertex 1 1 1 vertex 1 1 0 endloop endfacet
facet normal -1 0 0 outer loop vertex 0 0 0 vertex 0 0 1 vertex 0 1 1 endloop endfacet
facet normal -1 0 0 outer loop vertex 0 0 0 vertex 0 1 1 vertex 0 1 0 endloop endfacet
facet normal 1 0 0 outer loop vertex 1 0 0 vertex 1 1 0 vertex 1 1 1 endloop endfacet
facet normal 1 0 0 outer loop vertex 1 0 0 vertex 1 1 1 vertex 1 0 1 endloop endfacet
endsolid cube
)";
  write("objects/meshes/cube.stl", stl);
  write("objects/cube.xml", wrap("<body name='cube' kind='rigid' density='1000'>\n"
                                 "<geom type='mesh' file='meshes/cube.stl' scale='0.1'/></body>"));
  const std::string top = write("scene.xml", wrap("<include file='objects/cube.xml'/>"));
  auto model = loadScene(top);
  const Body& cube = model->bodies[model->body("cube")];
  EXPECT_NEAR(cube.mass.mass, 1.0, 1e-9);
  EXPECT_TRUE(cube.mass.com.isApprox(Vec3::Constant(0.05), 1e-9));
  const double i_box = 1.0 * (0.01 + 0.01) / 12.0;  // analytic cube inertia about its centre
  EXPECT_NEAR(cube.mass.inertia(0, 0), i_box, 1e-12);
  EXPECT_NEAR(cube.mass.inertia(2, 2), i_box, 1e-12);
  EXPECT_NEAR(cube.mass.inertia(0, 1), 0.0, 1e-12);
}

TEST_F(SceneXmlFiles, BrokenMeshesAreRejected) {
  write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  write("garbage.stl", std::string("\x01\x02 not a mesh at all \xff", 22));
  write("empty.ply", "");
  for (const char* file : {"nan.obj", "garbage.stl", "empty.ply"}) {
    const std::string err = loadError(wrap(std::string("<body name='a' kind='fixed'>\n<geom type='mesh' file='") + file +
                                           "'/></body>"),
                                      dir_.string());
    EXPECT_NE(err.find("test.xml:3:"), std::string::npos) << file << ": " << err;
    EXPECT_NE(err.find(file), std::string::npos) << file << ": " << err;
  }
}

TEST(SceneXml, OpenMeshCannotGiveInertia) {
  // A single triangle: fine as fixed geometry, not as a rigid body's volume.
  const fs::path p = fs::temp_directory_path() / ("graspsim_open_" + std::to_string(::getpid()) + ".obj");
  std::ofstream(p) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string dir = p.parent_path().string();  // the scene may read there
  EXPECT_EQ(loadError(wrap("<body name='a' kind='fixed'><geom type='mesh' file='" + p.string() + "'/></body>"), dir), "");
  const std::string err =
      loadError(wrap("<body name='a' kind='rigid' density='10'>\n<geom type='mesh' file='" + p.string() + "'/></body>"), dir);
  EXPECT_NE(err.find("is not closed"), std::string::npos) << err;
  fs::remove(p);
}

}  // namespace
}  // namespace graspsim
