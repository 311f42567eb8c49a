// The bundled object database: the committed files are exactly what the generator makes, every
// mesh bounds a solid, and the objects suit the SDH hand and the overhead camera.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <set>
#include <sstream>

#include "assets/generator/object_files.h"
#include "assets/generator/objects.h"

namespace graspsim::objectgen {
namespace {

namespace fs = std::filesystem;

const fs::path kObjectDir = fs::path(GRASPSIM_ASSET_DIR) / "objects";
const char* kRegenerate = "regenerate with: graspsim_make_objects assets/objects (or make regenerate_objects)";

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::vector<ObjectRecipe>& database() {
  static const std::vector<ObjectRecipe> db = makeObjectDatabase();
  return db;
}

// Reads back the OBJ subset we write ("v x y z", "f a b c"), so the mesh checks below run on the
// committed bytes a loader will see, not on the generator's in-memory copy.
TriMesh parseObj(const std::string& text) {
  TriMesh mesh;
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    fields.imbue(std::locale::classic());
    std::string tag;
    fields >> tag;
    if (tag == "v") {
      Vec3 v;
      fields >> v.x() >> v.y() >> v.z();
      mesh.vertices.push_back(v);
    } else if (tag == "f") {
      std::array<int, 3> t;
      fields >> t[0] >> t[1] >> t[2];
      mesh.triangles.push_back({t[0] - 1, t[1] - 1, t[2] - 1});
    }
  }
  return mesh;
}

TEST(ObjectGenerator, CommittedFilesAreExactlyWhatTheGeneratorWrites) {
  const fs::path dir = fs::path(::testing::TempDir()) / "graspsim_objectgen_test";
  fs::remove_all(dir);
  const std::vector<std::string> names = writeObjectDatabase(dir.string());
  size_t meshes = 0;
  for (const ObjectRecipe& object : database()) meshes += object.meshes.size();
  ASSERT_EQ(names.size(), meshes + database().size() + 1u) << "every mesh, one XML per object, objects.json";
  ASSERT_EQ(meshes, 15u + 1u + 2u) << "15 objects, the mug's handle and the two sprayers' heads";
  for (const std::string& name : names) {
    ASSERT_TRUE(fs::exists(kObjectDir / name)) << name << " is not committed; " << kRegenerate;
    EXPECT_TRUE(readFile(dir / name) == readFile(kObjectDir / name))
        << name << " differs from the committed copy; " << kRegenerate;
  }
  // And nothing stale: every database file in the folder is one we generate.
  const std::set<std::string> generated(names.begin(), names.end());
  for (const auto& entry : fs::directory_iterator(kObjectDir)) {
    const std::string ext = entry.path().extension().string();
    const std::string file = entry.path().filename().string();
    const bool support_modes = file.size() > 13 && file.compare(file.size() - 13, 13, ".support.json") == 0;
    if ((ext == ".obj" || ext == ".xml" || ext == ".json") && !support_modes) {  // support modes: `graspsim support`
      EXPECT_TRUE(generated.count(entry.path().filename().string())) << entry.path() << " is not generated any more";
    }
  }
  fs::remove_all(dir);
}

TEST(ObjectGenerator, OutputIsDeterministic) {
  const auto a = renderObjectDatabase(makeObjectDatabase());
  const auto b = renderObjectDatabase(makeObjectDatabase());
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].content == b[i].content) << a[i].name;
}

TEST(ObjectGenerator, EveryMeshBoundsAnOutwardSolid) {
  for (const ObjectRecipe& object : database()) {
    for (const ObjectMesh& part : object.meshes) {
      SCOPED_TRACE(part.file);
      const TriMesh mesh = parseObj(readFile(kObjectDir / part.file));
      ASSERT_EQ(findMeshDefect(mesh), "");
      ASSERT_EQ(mesh.numVertices(), part.mesh.numVertices());
      ASSERT_EQ(mesh.numTriangles(), part.mesh.numTriangles());
      const MeshTopology topo = analyzeTopology(mesh);
      EXPECT_EQ(topo.boundary_edges, 0u);
      EXPECT_EQ(topo.nonmanifold_edges, 0u);
      EXPECT_EQ(topo.misoriented_edges, 0u);
      EXPECT_EQ(topo.degenerate_triangles, 0u);
      EXPECT_GT(solidProperties(mesh).volume, 0.0) << "inside-out";

      // Stricter than analyzeTopology's exact-zero test: no sliver a physics engine would choke on.
      double min_area = 1;
      for (const auto& t : mesh.triangles) {
        const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
        min_area = std::min(min_area, 0.5 * (b - a).cross(c - a).norm());
      }
      EXPECT_GT(min_area, 1e-9) << "[m^2] smallest triangle";

      // Watertight by index: no two vertices at one position (a duplicated seam would pass the
      // edge checks above only if its triangles used both copies, so check directly), none unused.
      std::set<std::array<double, 3>> positions;
      for (const Vec3& v : mesh.vertices) positions.insert({v.x(), v.y(), v.z()});
      EXPECT_EQ(positions.size(), mesh.numVertices()) << "duplicated vertex positions";
      std::vector<bool> used(mesh.numVertices(), false);
      for (const auto& t : mesh.triangles)
        for (int k : t) used[k] = true;
      EXPECT_EQ(std::count(used.begin(), used.end(), false), 0) << "unused vertices";
    }
  }
}

TEST(ObjectGenerator, ObjectsStandOnTheTableCentredOnZ) {
  for (const ObjectRecipe& object : database()) {
    SCOPED_TRACE(object.name);
    const ObjectSummary s = summarize(object);
    EXPECT_NEAR(s.bounds.min().z(), 0.0, 1e-9) << "base at z = 0";
    EXPECT_NEAR(s.centroid.x(), 0.0, 1e-5);
    EXPECT_NEAR(s.centroid.y(), 0.0, 1e-5);
  }
}

// The objects of one set ("paper" or "full_size"), in database order.
std::vector<ObjectRecipe> objectsOfSet(const std::string& set) {
  std::vector<ObjectRecipe> out;
  for (const ObjectRecipe& object : database())
    if (object.set == set) out.push_back(object);
  return out;
}

TEST(ObjectGenerator, PaperSetIsCappedAtTenCentimetresFullSizeSetIsTall) {
  ASSERT_EQ(objectsOfSet("paper").size(), 10u);
  ASSERT_EQ(objectsOfSet("full_size").size(), 5u);
  ASSERT_EQ(database().size(), 15u) << "no object outside the two sets";
  for (const ObjectRecipe& object : objectsOfSet("paper")) EXPECT_LE(summarize(object).bounds.sizes().z(), 0.10 + 1e-9);
  for (const ObjectRecipe& object : objectsOfSet("full_size")) {
    SCOPED_TRACE(object.name);
    EXPECT_GE(summarize(object).bounds.sizes().z(), 0.18) << "everyday height";
  }
}

TEST(ObjectGenerator, SizesAndMassesSuitTheHand) {
  for (const ObjectRecipe& object : database()) {
    SCOPED_TRACE(object.name);
    const ObjectSummary s = summarize(object);
    const Vec3 size = s.bounds.sizes();
    // Width: the narrowest horizontal extent, the one the fingers close across.
    const double width = std::min(size.x(), size.y());
    EXPECT_GE(width, 0.04);
    EXPECT_LE(width, 0.12);
    EXPECT_LE(std::max(size.x(), size.y()), 0.20) << "longest horizontal extent";
    EXPECT_GE(size.z(), 0.03);
    EXPECT_LE(size.z(), 0.25);
    EXPECT_GE(s.mass, 0.050);
    EXPECT_LE(s.mass, 0.500);
  }
}

// Hue in degrees, HSV saturation and value of an RGB colour.
struct Hsv {
  double hue, saturation, value;
};
Hsv toHsv(const Vec3& c) {
  const double hi = c.maxCoeff(), lo = c.minCoeff(), d = hi - lo;
  double hue = 0;
  if (d > 0) {
    if (hi == c.x()) hue = 60 * std::fmod((c.y() - c.z()) / d + 6, 6);
    else if (hi == c.y()) hue = 60 * ((c.z() - c.x()) / d + 2);
    else hue = 60 * ((c.x() - c.y()) / d + 4);
  }
  return {hue, hi > 0 ? d / hi : 0, hi};
}

void expectSaturatedDistinctColours(const std::vector<ObjectRecipe>& db) {
  for (const ObjectRecipe& object : db) {
    SCOPED_TRACE(object.name);
    EXPECT_GE(object.color.minCoeff(), 0.0);
    EXPECT_LE(object.color.maxCoeff(), 1.0);
    const Hsv hsv = toHsv(object.color);
    EXPECT_GE(hsv.saturation, 0.7) << "the camera segments objects from a grey table by saturation";
    EXPECT_GE(hsv.value, 0.6);
  }
  for (size_t i = 0; i < db.size(); ++i) {
    for (size_t j = i + 1; j < db.size(); ++j) {
      const double d = std::abs(toHsv(db[i].color).hue - toHsv(db[j].color).hue);
      EXPECT_GE(std::min(d, 360 - d), 28.0) << db[i].name << " vs " << db[j].name;
    }
  }
}

// Distinct within each set: a full-size object keeps its paper counterpart's colour (the camera
// sees one object at a time, so colours only need to differ from the table and within a set).
TEST(ObjectGenerator, ColoursAreSaturatedAndDistinct) {
  expectSaturatedDistinctColours(objectsOfSet("paper"));
  expectSaturatedDistinctColours(objectsOfSet("full_size"));
}

TEST(ObjectGenerator, SceneFilesDescribeEachBody) {
  const std::set<std::string> materials = {"plastic", "rubber", "aluminum", "wood", "steel", "cardboard", "glass"};
  std::set<std::string> names;
  for (const ObjectRecipe& object : database()) {
    SCOPED_TRACE(object.name);
    EXPECT_TRUE(names.insert(object.name).second) << "duplicate name";
    EXPECT_TRUE(materials.count(object.material));
    EXPECT_EQ(object.description.find("--"), std::string::npos) << "would end the XML comment";
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_string(bodyXml(object).c_str()));
    const pugi::xml_node body = doc.child("graspsim").child("body");
    EXPECT_STREQ(body.attribute("name").value(), object.name.c_str());
    EXPECT_STREQ(body.attribute("kind").value(), "rigid");
    EXPECT_STREQ(body.attribute("material").value(), object.material.c_str());
    EXPECT_DOUBLE_EQ(body.attribute("density").as_double(), object.density);
    size_t k = 0;
    for (const pugi::xml_node geom : body.children("geom")) {
      ASSERT_LT(k, object.meshes.size());
      EXPECT_STREQ(geom.attribute("type").value(), "mesh");
      EXPECT_STREQ(geom.attribute("file").value(), object.meshes[k].file.c_str());
      EXPECT_TRUE(fs::exists(kObjectDir / geom.attribute("file").value()));
      ++k;
    }
    EXPECT_EQ(k, object.meshes.size());
  }
}

TEST(ObjectGenerator, CatalogueListsEveryObject) {
  const nlohmann::json catalog = nlohmann::json::parse(readFile(kObjectDir / "objects.json"));
  const auto& objects = catalog.at("objects");
  ASSERT_EQ(objects.size(), database().size());
  for (size_t i = 0; i < objects.size(); ++i) {
    const ObjectRecipe& object = database()[i];
    const ObjectSummary s = summarize(object);
    EXPECT_EQ(objects[i].at("name"), object.name);
    EXPECT_EQ(objects[i].at("set"), object.set);
    EXPECT_EQ(objects[i].at("material"), object.material);
    EXPECT_NEAR(objects[i].at("mass").get<double>(), s.mass, 1e-4);
    EXPECT_NEAR(objects[i].at("volume").get<double>(), s.volume, 1e-9);
    EXPECT_EQ(objects[i].at("files").at("meshes").size(), object.meshes.size());
  }
}

}  // namespace
}  // namespace graspsim::objectgen
