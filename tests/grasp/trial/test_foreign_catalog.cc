// The foreign-object catalogue (assets/objects/foreign/foreign.json): every entry loads as a trial
// object of its fit size with a mass, says where it came from and under which licence, and what it
// records about its mesh (triangles, closed) is true; bad entries are refused naming file and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/common/error.h"
#include "core/io/mesh_import.h"
#include "grasp/campaign/campaign.h"
#include "grasp/trial/foreign_catalog.h"
#include "grasp/trial/object_scene.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

const ForeignCatalog& bundled() {
  static const ForeignCatalog catalog = loadForeignCatalog(foreignCatalogPath(GRASPSIM_ASSET_DIR));
  return catalog;
}

TEST(ForeignCatalog, HasTheObjectsTheDatabaseNeeds) {
  EXPECT_GE(bundled().objects.size(), 10u) << "issue 12: at least 10 meshes the project did not generate";
  EXPECT_GE(objectNames(GRASPSIM_ASSET_DIR).size(), 20u) << "database + foreign objects";
}

TEST(ForeignCatalog, EveryEntryNamesItsSourceAndLicence) {
  for (const ForeignObject& o : bundled().objects) {
    SCOPED_TRACE(o.name);
    for (const std::string* field : {&o.source.package, &o.source.version, &o.source.path, &o.licence, &o.copyright})
      EXPECT_FALSE(field->empty());
    EXPECT_TRUE(fs::is_regular_file(bundled().meshPath(o)));
  }
}

// What the catalogue says about the file is what importing it finds, before the repair.
TEST(ForeignCatalog, RecordedTopologyIsTheFilesAsRead) {
  for (const ForeignObject& o : bundled().objects) {
    SCOPED_TRACE(o.name);
    const MeshRepairReport r = importRepairedMesh(bundled().meshPath(o), SourceLoc{o.file, 0}).repair;
    EXPECT_EQ(static_cast<int>(r.input_triangles), o.triangles);
    EXPECT_EQ(r.boundary_edges_before == 0 && r.nonmanifold_edges_before == 0, o.closed);
  }
}

// Each object builds as a trial scene: scaled to its fit size, standing on the table, with the
// mass of its material filling its solid (its convex hull's where the repaired mesh stays open),
// no larger than its bounding box full of it.
TEST(ForeignCatalog, EveryEntryLoadsAtItsFitSizeWithAMass) {
  for (const ForeignObject& o : bundled().objects) {
    SCOPED_TRACE(o.name);
    ObjectSource source;
    source.name = o.name;
    const ObjectScene scene = buildObjectScene(GRASPSIM_ASSET_DIR, source);
    ImportedMesh mesh = importRepairedMesh(scene.source.mesh, SourceLoc{o.file, 0});
    mesh.scale(Vec3::Constant(scene.mesh_scale));
    const Vec3 size = mesh.surface.bounds().sizes();
    EXPECT_NEAR(size.maxCoeff(), o.fit_size, 1e-9 * o.fit_size);
    const double mass = scene.model->bodies[scene.object_body].mass.mass;
    EXPECT_GT(mass, 0.0);
    EXPECT_LE(mass, o.density * size.prod() * (1 + 1e-9));  // a box fills its bounding box
    const double volume = solidProperties(mesh.mass_solid ? *mesh.mass_solid : mesh.surface).volume;
    EXPECT_NEAR(mass, o.density * volume, 1e-6 * mass);
    EXPECT_EQ(scene.source.density, o.density);
  }
}

TEST(ForeignCatalog, CampaignsNameForeignObjectsLikeDatabaseOnes) {
  CampaignConfig c;
  c.objects = {bundled().objects.front().name, "block"};
  c.supports = {0};
  c.cases = {1};
  c.seeds = {1};
  const auto trials = planTrials(c, GRASPSIM_ASSET_DIR);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[0].config.object.name, bundled().objects.front().name);
  c.objects = {"no_such_thing"};
  EXPECT_THROW(planTrials(c, GRASPSIM_ASSET_DIR), InputError);
}

// ---- bad catalogues ----

class BadCatalog : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("graspsim_foreign_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir / "objects/foreign"); }
  void TearDown() override { fs::remove_all(dir); }
  std::string path() const { return (dir / "objects/foreign/foreign.json").string(); }

  // A valid entry with `key` set to `value` (a JSON fragment), or removed when `value` is empty.
  void writeWith(const std::string& key, const std::string& value) {
    nlohmann::json entry = {{"name", "thing"}, {"description", "a thing"}, {"file", "thing.off"}, {"format", "off"},
                            {"fit_size", 0.08}, {"material", "plastic"}, {"density", 900},
                            {"source", {{"package", "p"}, {"version", "1"}, {"path", "usr/share/thing.off"}}},
                            {"licence", "CC0-1.0"}, {"copyright", "nobody"}, {"closed", true}, {"triangles", 12}};
    nlohmann::json::json_pointer at("/" + key);
    if (value.empty())
      entry.erase(key);
    else
      entry[at] = nlohmann::json::parse(value);
    std::ofstream(path()) << nlohmann::json{{"units", "SI"}, {"objects", {entry}}}.dump(1);
  }

  // The catalogue is refused with a message naming the file and `field`.
  void expectRefused(const std::string& field) {
    try {
      loadForeignCatalog(path());
      FAIL() << "accepted a catalogue with a bad " << field;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path()), std::string::npos) << what;
      EXPECT_NE(what.find(field), std::string::npos) << what;
    }
  }
};

TEST_F(BadCatalog, TheValidEntryLoads) {
  writeWith("name", "\"thing\"");
  EXPECT_EQ(loadForeignCatalog(path()).objects.at(0).fit_size, 0.08);
}

TEST_F(BadCatalog, MissingOrEmptyProvenanceIsNamed) {
  writeWith("licence", "");
  expectRefused("objects[0].licence");
  writeWith("licence", "\" \"");
  expectRefused("objects[0].licence");
  writeWith("source/package", "\"\"");
  expectRefused("objects[0].source.package");
  writeWith("source", "");
  expectRefused("objects[0].source");
  writeWith("copyright", "3");
  expectRefused("objects[0].copyright");
}

TEST_F(BadCatalog, ImplausibleSizesAndMaterialsAreNamed) {
  writeWith("fit_size", "2.0");  // a 2 m object in the hand
  expectRefused("objects[0].fit_size");
  writeWith("fit_size", "0");
  expectRefused("objects[0].fit_size");
  writeWith("density", "-5");
  expectRefused("objects[0].density");
  writeWith("material", "\"unobtainium\"");
  expectRefused("objects[0].material");
  writeWith("triangles", "0");
  expectRefused("objects[0].triangles");
}

TEST_F(BadCatalog, FilesOutsideTheCatalogueOrOfOtherFormatsAreNamed) {
  writeWith("file", "\"../objects.json\"");
  expectRefused("objects[0].file");
  writeWith("file", "\"thing.fbx\"");  // a format the importer refuses
  expectRefused("objects[0].file");
  writeWith("format", "\"stl\"");  // thing.off
  expectRefused("objects[0].format");
  writeWith("name", "\"Thing 2\"");
  expectRefused("objects[0].name");
  writeWith("colour", "\"red\"");
  expectRefused("colour");
}

TEST_F(BadCatalog, ANameListedTwiceIsNamed) {
  writeWith("name", "\"thing\"");
  nlohmann::json j = nlohmann::json::parse(std::ifstream(path()));
  j["objects"].push_back(j["objects"][0]);
  std::ofstream(path()) << j.dump(1);
  expectRefused("objects[1].name");
}

TEST_F(BadCatalog, AForeignNameThatIsADatabaseNameIsRefused) {
  fs::copy_file(fs::path(GRASPSIM_ASSET_DIR) / "objects/objects.json", dir / "objects/objects.json");
  writeWith("name", "\"block\"");
  try {
    objectNames(dir.string());
    FAIL() << "accepted a foreign 'block'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("block"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspsim
