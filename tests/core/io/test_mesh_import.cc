// Mesh import cannot take graspsim down: hostile files are refused by their declared sizes before
// assimp reads them, and what assimp does with the rest (crash, exhaust memory, take too long)
// happens in the helper process and comes back as an InputError naming the file.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "core/common/sanitized_build.h"
#include "core/io/mesh_import.h"
#include "core/mesh/tri_mesh.h"
#include "tests/core/io/temp_dir.h"

namespace graspsim {
namespace {

using MeshImport = test::TempDir;

// The error importMesh reports for `file`, or "" when it imports.
std::string importError(const std::string& file, const MeshImportLimits& limits = {}) {
  try {
    importMesh(file, SourceLoc{"scene.xml", 7}, limits);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

// A flat n x n grid of unit squares, two triangles each, as OBJ text.
std::string gridObj(int n) {
  std::ostringstream out;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) out << "v " << i << ' ' << j << " 0\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j + 1, b = a + 1, c = a + n + 1, d = c + 1;
      out << "f " << a << ' ' << b << ' ' << d << "\nf " << a << ' ' << d << ' ' << c << '\n';
    }
  return out.str();
}

const char* kTetrahedronOff = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

TEST_F(MeshImport, AWellFormedMeshComesBackWhole) {
  const TriMesh m = importMesh(write("tet.off", kTetrahedronOff), SourceLoc{"scene.xml", 7});
  EXPECT_EQ(m.numVertices(), 4u);
  ASSERT_EQ(m.numTriangles(), 4u);
  EXPECT_TRUE(analyzeTopology(m).closed());
  EXPECT_NEAR(solidProperties(m).volume, 1.0 / 6.0, 1e-12);
}

TEST_F(MeshImport, OffHeaderClaimingMoreThanTheFileHoldsIsRefusedBeforeImport) {
  // assimp's OFF reader allocates the declared faces, fills fewer, and then fails an internal
  // assertion (abort) in its triangulation step.
  const std::string file = write("overclaim.off", "OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n");
  const std::string err = importError(file);
  EXPECT_NE(err.find("scene.xml:7: mesh '" + file + "': OFF header declares 8 vertices and 12 faces, but only 5 lines"),
            std::string::npos)
      << err;
  // Form feeds end lines for assimp: they are not data either.
  EXPECT_NE(importError(write("ff.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n\f\n")).find("only 3 lines"), std::string::npos);
  EXPECT_NE(importError(write("neg.off", "OFF\n-4 -2 0\n0 0 0\n")).find("must be integers >= 0"), std::string::npos);
}

TEST_F(MeshImport, DeclaredCountsAboveTheCapsAreRefusedWithoutImporting) {
  // With too little memory for any import, only a refusal that reads no more than the header
  // and the line structure can give this message.
  MeshImportLimits tight;
  tight.max_triangles = 1000;
  tight.max_memory_mib = 16;
  EXPECT_NE(importError(write("grid.obj", gridObj(30)), tight).find("face lines declare more than 1000 triangles"),
            std::string::npos);
  EXPECT_NE(importError(write("huge.off", "OFF\n3 2000000000 0\n0 0 0\n"), tight).find("2000000000 faces"),
            std::string::npos);
  std::string stl(84, '\0');
  stl[80] = '\x10', stl[81] = '\x27';  // 10000 triangles declared, none present
  EXPECT_NE(importError(write("short.stl", stl), tight).find("binary STL declares 10000 triangles"), std::string::npos);
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                          "element face 900\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_NE(importError(write("short.ply", ply), tight).find("declares at least 909 numbers"), std::string::npos);
}

TEST_F(MeshImport, ColladaNodeInstancingItselfIsRefused) {
  const std::string dae = R"(<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <library_nodes>
    <node id="a"><node id="inner"><instance_node url="#b"/></node></node>
    <node id="b"><instance_node url="#a"/></node>
  </library_nodes>
  <library_visual_scenes><visual_scene id="s"><node id="root"><instance_node url="#a"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
  const std::string err = importError(write("cycle.dae", dae));
  EXPECT_NE(err.find("instances itself, directly or through other nodes"), std::string::npos) << err;
}

TEST_F(MeshImport, ACrashInsideAssimpIsAnInputErrorAndGraspsimGoesOn) {
  // Collada nodes nested 100000 deep: assimp recurses per level and overflows its stack.
  std::string dae = R"(<?xml version="1.0"?><COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">)"
                    R"(<library_visual_scenes><visual_scene id="s">)";
  for (int i = 0; i < 100000; ++i) dae += "<node>";
  for (int i = 0; i < 100000; ++i) dae += "</node>";
  dae += R"(</visual_scene></library_visual_scenes><scene><instance_visual_scene url="#s"/></scene></COLLADA>)";
  const std::string file = write("deep.dae", dae);
  const std::string err = importError(file);
  EXPECT_NE(err.find("mesh '" + file + "': mesh import crashed (SIGSEGV)"), std::string::npos) << err;
  EXPECT_EQ(importMesh(write("tet.off", kTetrahedronOff), SourceLoc{}).numTriangles(), 4u);  // still here
}

TEST_F(MeshImport, RunningOutOfMemoryIsAnInputError) {
  if (kSanitizedBuild) GTEST_SKIP() << "under a sanitizer the helper runs without its address-space limit (its shadow memory)";
  const std::string file = write("grid.obj", gridObj(300));  // 180000 triangles: fine with the default limit
  EXPECT_EQ(importMesh(file, SourceLoc{}).numTriangles(), 180000u);
  MeshImportLimits small;
  small.max_memory_mib = 64;
  EXPECT_NE(importError(file, small).find("ran out of memory (limit 64 MiB)"), std::string::npos) << importError(file, small);
}

TEST_F(MeshImport, AFileImportedAgainGivesItsCurrentContentsNeverAStaleMesh) {
  const std::string file = write("again.off", kTetrahedronOff);
  const TriMesh first = importMesh(file, SourceLoc{});
  const TriMesh second = importMesh(file, SourceLoc{});  // remembered by this process
  EXPECT_EQ(second.vertices, first.vertices);
  EXPECT_EQ(second.triangles, first.triangles);
  // The same name, other contents (a unit square made of two triangles, then a bigger tetrahedron).
  write("again.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  EXPECT_EQ(importMesh(file, SourceLoc{}).numTriangles(), 2u);
  write("again.off", "OFF\n4 4 0\n0 0 0\n2 0 0\n0 2 0\n0 0 2\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  const TriMesh bigger = importMesh(file, SourceLoc{});
  ASSERT_EQ(bigger.numTriangles(), 4u);
  EXPECT_DOUBLE_EQ(bigger.bounds().max().maxCoeff(), 2.0);
}

TEST_F(MeshImport, AnImportPastItsWallClockLimitIsStopped) {
  const std::string file = write("grid.obj", gridObj(300));
  MeshImportLimits hurried;
  hurried.timeout_seconds = 0.001;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string err = importError(file, hurried);
  EXPECT_NE(err.find("mesh import took longer than 0.001 s"), std::string::npos) << err;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
}

TEST_F(MeshImport, ConcurrentImportsFromThreadsAgree) {
  // Trials import on worker threads: each import is its own process and pipe.
  const std::string file = write("grid.obj", gridObj(40));
  const TriMesh reference = importMesh(file, SourceLoc{});
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < 5; ++k) {
        const TriMesh m = importMesh(file, SourceLoc{});
        mismatches[t] += m.vertices != reference.vertices || m.triangles != reference.triangles;
      }
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

}  // namespace
}  // namespace graspsim
