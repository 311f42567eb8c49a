// Mesh intake: meshes damaged the way real files are load, closed ones after repair keep the
// mass properties of the undamaged original, and open ones get those of their convex hull,
// checked against the analytic solids.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/io/mesh_import.h"
#include "core/io/scene_xml.h"
#include "tests/core/io/damaged_meshes.h"
#include "tests/core/io/temp_dir.h"

namespace graspsim {
namespace {

using MeshRepair = test::TempDir;

const Vec3 kBox(0.06, 0.04, 0.10);  // [m]
constexpr int kGrid = 4;

// assimp hands coordinates on as float32: mass properties agree to about 1e-7 relative.
constexpr double kFloatTol = 1e-6;

// Mass properties of what the body will get: the mass solid, else the (closed) surface.
SolidProperties massOf(const ImportedMesh& m) { return solidProperties(m.mass_solid ? *m.mass_solid : m.surface); }

void expectBoxSolid(const SolidProperties& p, const Vec3& size, const Vec3& centre, double tol = kFloatTol) {
  const test::BoxSolid box = test::boxSolid(size);
  EXPECT_NEAR(p.volume, box.volume, tol * box.volume);
  EXPECT_LT((p.centroid - centre).norm(), tol * size.norm());
  EXPECT_LT((p.inertia_unit - box.inertia_unit).norm(), tol * box.inertia_unit.norm()) << p.inertia_unit;
}

ImportedMesh load(const std::string& file) { return importRepairedMesh(file, SourceLoc{"test", 1}); }

// A grid-meshed box of size `size` without its top face (+z, the fifth of gridBox's six faces).
TriMesh cubeWithoutTop(const Vec3& size) {
  TriMesh box = test::gridBox(size, kGrid);
  std::vector<int> top;
  for (int t = 4 * 2 * kGrid * kGrid; t < 5 * 2 * kGrid * kGrid; ++t) top.push_back(t);
  test::removeTriangles(box, top);
  return box;
}

TEST_F(MeshRepair, AnUndamagedBoxIsLeftAsItIs) {
  const ImportedMesh m = load(write("box.off", test::offText(test::gridBox(kBox, kGrid))));
  EXPECT_TRUE(analyzeTopology(m.surface).closed());
  EXPECT_FALSE(m.mass_solid);
  EXPECT_EQ(m.repair.holes_filled + m.repair.removed_triangles, 0u);
  expectBoxSolid(massOf(m), kBox, Vec3::Zero());
}

TEST_F(MeshRepair, PerFaceVerticesAreMergedAndTheBoxIsClosed) {
  const TriMesh soup = test::perFaceVertices(test::gridBox(kBox, kGrid));
  const ImportedMesh m = load(write("box_soup.obj", test::objText(soup)));
  EXPECT_EQ(m.repair.merged_vertices, soup.numVertices() - m.surface.numVertices());
  EXPECT_TRUE(analyzeTopology(m.surface).closed());
  EXPECT_FALSE(m.repair.mass_from_hull);
  expectBoxSolid(massOf(m), kBox, Vec3::Zero());
}

TEST_F(MeshRepair, PunchedHolesAreFilledAndTheVolumeIsTheOriginals) {
  TriMesh box = test::gridBox(kBox, kGrid);
  test::removeTriangles(box, {5, 6, 7, 40, 41, 90});  // holes in three faces
  ASSERT_GT(analyzeTopology(box).boundary_edges, 0u);
  const ImportedMesh m = load(write("holes.ply", test::plyAsciiText(box)));
  EXPECT_GT(m.repair.boundary_edges_before, 0u);
  EXPECT_GE(m.repair.holes_filled, 3u);
  EXPECT_EQ(m.repair.boundary_edges_after, 0u);
  EXPECT_TRUE(analyzeTopology(m.surface).closed());
  expectBoxSolid(massOf(m), kBox, Vec3::Zero());  // the holes were planar: filled exactly
}

TEST_F(MeshRepair, FlippedFacesAreOrientedOutward) {
  TriMesh box = test::gridBox(kBox, kGrid);
  test::flipTriangles(box, 3);
  ASSERT_GT(analyzeTopology(box).misoriented_edges, 0u);
  const ImportedMesh m = load(write("flipped.off", test::offText(box)));
  EXPECT_GT(m.repair.misoriented_edges_before, 0u);
  const MeshTopology after = analyzeTopology(m.surface);
  EXPECT_TRUE(after.closed());
  EXPECT_TRUE(after.consistentlyOriented());
  expectBoxSolid(massOf(m), kBox, Vec3::Zero());
}

TEST_F(MeshRepair, AllFacesInsideOutAreTurnedOutward) {
  TriMesh box = test::gridBox(kBox, kGrid);
  test::flipTriangles(box, 1);
  ASSERT_LT(solidProperties(box).volume, 0);
  expectBoxSolid(massOf(load(write("inside_out.off", test::offText(box)))), kBox, Vec3::Zero());
}

TEST_F(MeshRepair, DegenerateTrianglesAreRemoved) {
  TriMesh box = test::gridBox(kBox, kGrid);
  const int n = static_cast<int>(box.vertices.size());
  box.vertices.push_back(box.vertices[0]);                                 // a duplicate of vertex 0
  box.triangles.push_back({0, 0, 1});                                      // repeated corner
  box.triangles.push_back({0, n, 1});                                      // repeated after merging
  box.triangles.push_back(box.triangles[3]);                               // a duplicate triangle
  const ImportedMesh m = load(write("degenerate.obj", test::objText(box)));
  EXPECT_GE(m.repair.removed_triangles, 3u);
  EXPECT_TRUE(analyzeTopology(m.surface).closed());
  expectBoxSolid(massOf(m), kBox, Vec3::Zero());
}

TEST_F(MeshRepair, ANonManifoldFinIsSplitOffAndTheBoxKeepsItsVolume) {
  TriMesh box = test::gridBox(kBox, 1);
  // A fin on a box edge: the +x face's edge from its corner (0,0) to (1,0), along y at z = -h,
  // which the -z face also uses.
  const Vec3 a = box.vertices[0], b = box.vertices[2];
  box.vertices.push_back(0.5 * (a + b) + Vec3(0.05, 0, -0.05));
  box.triangles.push_back({0, 2, static_cast<int>(box.vertices.size()) - 1});
  const TriMesh welded = test::perFaceVertices(box);  // and per-face vertices, so the edge is shared by position only
  const ImportedMesh m = load(write("fin.stl", test::stlAsciiText(welded)));
  EXPECT_EQ(m.repair.nonmanifold_edges_before, 1u);
  EXPECT_GE(m.repair.parts, 2u);
  // The box part stays closed and counts exactly; the fin is an open, flat part: its hull adds nothing.
  const SolidProperties p = massOf(m);
  EXPECT_NEAR(p.volume, kBox.prod(), kFloatTol * kBox.prod());
  EXPECT_LT(p.centroid.norm(), kFloatTol * kBox.norm());
}

TEST_F(MeshRepair, SeveralClosedPartsCountEachAndANestedShellIsACavity) {
  const Vec3 small(0.02, 0.02, 0.02), far(0.2, 0, 0);
  TriMesh two = test::gridBox(kBox, kGrid);
  two.append(test::gridBox(small, kGrid, far));
  const ImportedMesh parts = load(write("two.off", test::offText(two)));
  EXPECT_EQ(parts.repair.parts, 2u);
  const SolidProperties p = massOf(parts);
  EXPECT_NEAR(p.volume, kBox.prod() + small.prod(), kFloatTol * kBox.prod());
  EXPECT_LT((p.centroid - far * small.prod() / (kBox.prod() + small.prod())).norm(), kFloatTol * kBox.norm());

  TriMesh hollow = test::gridBox(kBox, kGrid);
  hollow.append(test::gridBox(small, kGrid));  // inside the big one, also wound outward
  const SolidProperties h = massOf(load(write("hollow.off", test::offText(hollow))));
  EXPECT_NEAR(h.volume, kBox.prod() - small.prod(), kFloatTol * kBox.prod());
  const Mat3 expected = test::boxSolid(kBox).inertia_unit - test::boxSolid(small).inertia_unit;
  EXPECT_LT((h.inertia_unit - expected).norm(), kFloatTol * expected.norm());
}

TEST_F(MeshRepair, AMissingFaceTooLargeToFillGetsTheHullsMassProperties) {
  // A cube without its top face: the hole spans most of the part, so it stays open, and the hull
  // of what is left is the whole cube.
  const Vec3 cube(0.05, 0.05, 0.05);
  const TriMesh box = cubeWithoutTop(cube);
  const ImportedMesh m = load(write("no_top.stl", test::stlBinaryBytes(box)));
  EXPECT_EQ(m.repair.boundary_edges_after, 4u * kGrid);
  EXPECT_EQ(m.repair.holes_left, 1u);
  EXPECT_TRUE(m.repair.mass_from_hull);
  ASSERT_TRUE(m.mass_solid);
  EXPECT_TRUE(analyzeTopology(*m.mass_solid).closed());
  expectBoxSolid(massOf(m), cube, Vec3::Zero());
  EXPECT_NE(inertiaNote(m.repair).find("inertia from the convex hull: 16 boundary edges"), std::string::npos)
      << inertiaNote(m.repair);
}

TEST_F(MeshRepair, AnOpenTubeGetsThePrismsMassProperties) {
  // A wide, short 24-gon tube without caps: each rim spans the part, so neither is filled.
  const double r = 0.05, hgt = 0.03;
  const int n = 24;
  const ImportedMesh m = load(write("tube.off", test::offText(test::prism(r, hgt, n, false))));
  EXPECT_EQ(m.repair.holes_left, 2u);
  ASSERT_TRUE(m.mass_solid);
  // The hull is the closed prism: area (n/2) r^2 sin(2 pi / n), centroid at half height,
  // I_zz = V r^2 (2 + cos(2 pi / n)) / 6 for a regular n-gon (about its axis).
  const double area = 0.5 * n * r * r * std::sin(2 * kPi / n), V = area * hgt;
  const SolidProperties p = massOf(m);
  EXPECT_NEAR(p.volume, V, kFloatTol * V);
  EXPECT_LT((p.centroid - Vec3(0, 0, hgt / 2)).norm(), kFloatTol * r);
  EXPECT_NEAR(p.inertia_unit(2, 2), V * r * r * (2 + std::cos(2 * kPi / n)) / 6, kFloatTol * V * r * r);
}

TEST_F(MeshRepair, ACapMissingFromATallCylinderIsFilled) {
  TriMesh can = test::prism(0.02, 0.1, 32);
  std::vector<int> top;  // the top fan: odd-numbered cap triangles after the 64 side triangles
  for (int t = 64 + 1; t < static_cast<int>(can.triangles.size()); t += 2) top.push_back(t);
  test::removeTriangles(can, top);
  const ImportedMesh m = load(write("can.obj", test::objText(can)));
  EXPECT_EQ(m.repair.holes_filled, 1u);
  EXPECT_FALSE(m.repair.mass_from_hull);
  const double V = solidProperties(test::prism(0.02, 0.1, 32)).volume;
  EXPECT_NEAR(massOf(m).volume, V, kFloatTol * V);
}

TEST_F(MeshRepair, UnusableMeshesAreOneClearError) {
  auto error = [&](const std::string& name, const std::string& text) {
    try {
      load(write(name, text));
      return std::string();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  };
  const std::string nan = error("nan.off", "OFF\n3 1 0\n0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n");
  EXPECT_NE(nan.find("nan.off': vertex 2 is not finite"), std::string::npos) << nan;
  const std::string flat = error("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n");
  EXPECT_NE(flat.find("flat.obj': no triangles left after repair"), std::string::npos) << flat;
  EXPECT_EQ(std::count(flat.begin(), flat.end(), '\n'), 0) << flat;
}

TEST_F(MeshRepair, RepairIsDeterministic) {
  TriMesh box = test::gridBox(kBox, kGrid);
  test::removeTriangles(box, {3, 17, 50});
  test::flipTriangles(box, 5);
  const std::string file = write("again.off", test::offText(box));
  const ImportedMesh a = load(file), b = load(file);
  ASSERT_EQ(a.surface.numTriangles(), b.surface.numTriangles());
  EXPECT_EQ(a.surface.vertices, b.surface.vertices);
  EXPECT_EQ(a.surface.triangles, b.surface.triangles);
}

// The import helper's output must not follow where malloc puts things: CGAL's hull triangulated
// a flat facet by memory order, so another machine (or GLIBC_TUNABLES) gave other triangles and
// other last bits of the mass. The helper is run under malloc settings that move its heap.
TEST_F(MeshRepair, TheHullSolidIsTheSameWhereverMallocPutsThings) {
  const std::vector<std::string> files = {write("tube64.off", test::offText(test::prism(0.05, 0.03, 64, false))),
                                          std::string(GRASPSIM_ASSET_DIR) + "/objects/foreign/mushroom.off",
                                          std::string(GRASPSIM_ASSET_DIR) + "/objects/foreign/spider.obj"};
  const char* layouts[] = {"glibc.malloc.hugetlb=1", "glibc.malloc.hugetlb=0", "glibc.malloc.mmap_threshold=4096",
                           "glibc.malloc.tcache_count=0"};
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    std::vector<ImportedMesh> runs;
    for (const char* layout : layouts) {
      ::setenv("GLIBC_TUNABLES", layout, 1);  // the helper inherits it (it adds its own only when unset)
      runs.push_back(load(file));
    }
    ::unsetenv("GLIBC_TUNABLES");
    ASSERT_TRUE(runs[0].mass_solid);
    EXPECT_TRUE(analyzeTopology(*runs[0].mass_solid).closed());
    for (std::size_t i = 1; i < runs.size(); ++i) {
      SCOPED_TRACE(layouts[i]);
      ASSERT_TRUE(runs[i].mass_solid);
      EXPECT_EQ(runs[i].mass_solid->vertices, runs[0].mass_solid->vertices);
      EXPECT_EQ(runs[i].mass_solid->triangles, runs[0].mass_solid->triangles);
      EXPECT_EQ(runs[i].surface.vertices, runs[0].surface.vertices);
      EXPECT_EQ(runs[i].surface.triangles, runs[0].surface.triangles);
    }
  }
}

// In a scene: a rigid body on an open mesh compiles with the hull's mass and says so; `fit`
// scales the mesh to its largest extent; a flat open mesh is one error, without a second line.
TEST_F(MeshRepair, SceneBodiesOnOpenMeshesGetTheHullsMassAndANote) {
  const Vec3 cube(0.05, 0.05, 0.05);
  const TriMesh box = cubeWithoutTop(cube);
  write("no_top.off", test::offText(box));
  const double density = 500;  // [kg/m^3]
  const std::string scene = write("s.xml", "<graspsim><body name='b' kind='rigid' density='500'>\n"
                                           "<geom name='shell' type='mesh' file='no_top.off' fit='0.1'/></body></graspsim>");
  const SceneModelPtr m = loadScene(scene);
  const Body& b = m->bodies[m->body("b")];
  EXPECT_NEAR(b.mass.mass, density * 0.1 * 0.1 * 0.1, kFloatTol * density * 1e-3);  // fitted to 10 cm
  EXPECT_NEAR(b.mass.inertia(0, 0), density * test::boxSolid(Vec3::Constant(0.1)).inertia_unit(0, 0), 1e-5 * b.mass.inertia(0, 0));
  ASSERT_EQ(b.mass_notes.size(), 1u);
  EXPECT_EQ(b.mass_notes[0], "shell: inertia from the convex hull: 16 boundary edges");

  write("sheet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4\nf 1 4 3\n");
  try {
    loadScene(write("flat.xml", "<graspsim><body name='b' kind='rigid' density='500'>\n"
                                "<geom type='mesh' file='sheet.obj'/></body></graspsim>"));
    ADD_FAILURE() << "a flat open mesh cannot give a rigid body mass";
  } catch (const InputError& e) {
    const std::string err = e.what();
    EXPECT_NE(err.find("flat.xml:2: mesh '"), std::string::npos) << err;
    EXPECT_NE(err.find("is not closed (4 boundary edges after repair) and its convex hull is flat"), std::string::npos) << err;
    EXPECT_EQ(err.find("has no mass"), std::string::npos) << err;  // no second, misleading line
  }
}

// An OBJ as assimp hands it over (a float32 vertex per face corner), welded at identical
// positions in first-seen order: what graspsim imported before it repaired meshes.
TriMesh weldedCorners(const std::string& path) {
  std::ifstream in(path);
  std::vector<Vec3> positions;
  TriMesh out;
  std::map<std::array<double, 3>, int> index;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") {
      float x, y, z;
      words >> x >> y >> z;
      positions.emplace_back(x, y, z);
    } else if (tag == "f") {
      std::vector<int> corners;
      for (std::string w; words >> w;) corners.push_back(std::stoi(w) - 1);
      for (size_t k = 1; k + 1 < corners.size(); ++k) {
        std::array<int, 3> t{};
        for (int c = 0; c < 3; ++c) {
          const Vec3& p = positions[corners[c == 0 ? 0 : k + c - 1]];
          auto [it, fresh] = index.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, static_cast<int>(out.vertices.size()));
          if (fresh) out.vertices.push_back(p);
          t[c] = it->second;
        }
        out.triangles.push_back(t);
      }
    }
  }
  return out;
}

// The database's meshes are clean: the repair must hand them over exactly as before (same
// vertices, triangles and order), so the bundled experiment's results do not move.
TEST(MeshRepairOfCleanMeshes, TheDatabaseMeshesComeThroughUnchanged) {
  // The generated database (assets/generator); foreign meshes added later may well need repair.
  for (const char* name : {"ball", "banana", "block", "bottle", "cereal_box", "cup", "mug", "mug_handle", "soda_can",
                           "spray_bottle", "spray_bottle_head", "tube"}) {
    const std::string file = std::string(GRASPSIM_ASSET_DIR) + "/objects/" + name + ".obj";
    SCOPED_TRACE(file);
    const ImportedMesh m = load(file);
    const TriMesh before = weldedCorners(file);
    EXPECT_EQ(m.surface.vertices, before.vertices);
    EXPECT_EQ(m.surface.triangles, before.triangles);
    EXPECT_FALSE(m.mass_solid);
    EXPECT_EQ(describeRepair(m.repair), "");
  }
}

// Every format a user would bring, with the same box: closed and of the box's volume.
TEST_F(MeshRepair, EveryFormatLoadsTheBox) {
  const TriMesh box = test::gridBox(kBox, 2);
  const std::vector<std::pair<std::string, std::string>> files = {
      {"box.stl", test::stlAsciiText(box)},  {"box_binary.stl", test::stlBinaryBytes(box)},
      {"box.obj", test::objText(box)},       {"box.ply", test::plyAsciiText(box)},
      {"box.off", test::offText(box)},       {"box.dae", test::colladaText(box)},
      {"box.gltf", test::gltfText(box)},     {"box.glb", test::glbBytes(box)},
      {"box.3mf", test::threeMfBytes(box)}};
  for (const auto& [name, bytes] : files) {
    SCOPED_TRACE(name);
    ImportedMesh m;
    try {
      m = load(write(name, bytes));
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_TRUE(analyzeTopology(m.surface).closed());
    EXPECT_FALSE(m.repair.mass_from_hull);
    // 3MF's unit is the millimetre; assimp passes coordinates on as written.
    EXPECT_NEAR(massOf(m).volume, kBox.prod(), kFloatTol * kBox.prod());
  }
}

}  // namespace
}  // namespace graspsim
