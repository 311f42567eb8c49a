// Convex decomposition (core/mesh/convex_decomposition.h): convex solids (and nearly convex ones)
// stay one piece, the
// database mug's handle and a notched block are cut into pieces that are each convex within the
// tolerance, cover the solid's surface, stay off its hole, and come out the same bits every time.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/io/scene_xml.h"
#include "core/mesh/convex_decomposition.h"

namespace graspsim {
namespace {

const std::string kObjects = std::string(GRASPSIM_ASSET_DIR) + "/objects";

TriMesh databaseMesh(const std::string& object, const std::string& geometry) {
  const SceneModelPtr model =
      loadSceneString("<graspsim><include file=\"" + object + ".xml\"/></graspsim>", "<test>", kObjects);
  for (const Geometry& g : model->bodies[0].geometries)
    if (g.name == geometry) return *std::get<MeshShape>(g.shape).mesh;
  ADD_FAILURE() << object << " has no geometry " << geometry;
  return {};
}

// A closed box [0, size] as 12 triangles, counter-clockwise from outside.
TriMesh box(const Vec3& size) {
  TriMesh m;
  for (int k = 0; k < 8; ++k) m.vertices.push_back(Vec3(k & 1 ? size.x() : 0, k & 2 ? size.y() : 0, k & 4 ? size.z() : 0));
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// An upside-down U: two 1 cm posts 3 cm high joined by a 1 cm bar on top (a 2 cm wide notch
// between them), its x-z outline extruded 2 cm along y; closed, outward, no inner faces.
TriMesh notchedBlock() {
  const double outline[8][2] = {{0, 0}, {1, 0}, {1, 3}, {3, 3}, {3, 0}, {4, 0}, {4, 4}, {0, 4}};  // [cm], counter-clockwise in x-z
  TriMesh m;
  for (double y : {0.0, 2.0})
    for (const auto& xz : outline) m.vertices.push_back(0.01 * Vec3(xz[0], y, xz[1]));
  const int cap[6][3] = {{0, 1, 2}, {0, 2, 7}, {2, 3, 7}, {3, 6, 7}, {3, 4, 5}, {3, 5, 6}};
  for (const auto& t : cap) {
    m.triangles.push_back({t[0], t[1], t[2]});          // y = 0, facing -y
    m.triangles.push_back({t[0] + 8, t[2] + 8, t[1] + 8});  // y = 2 cm, facing +y
  }
  for (int i = 0; i < 8; ++i) {
    const int a0 = i, b0 = (i + 1) % 8, a1 = a0 + 8, b1 = b0 + 8;
    m.triangles.push_back({a0, a1, b1});
    m.triangles.push_back({a0, b1, b0});
  }
  return m;
}

bool inBounds(const ConvexPiece& piece, const Vec3& p, double tolerance) {
  Eigen::AlignedBox3d b;
  for (const Vec3& q : piece.points) b.extend(q);
  return b.exteriorDistance(p) <= tolerance;
}

TEST(ConvexDecomposition, ConvexSolidsStayOnePieceOfTheirVertices) {
  const TriMesh cube = box(Vec3(0.02, 0.03, 0.04));
  const std::vector<ConvexPiece> pieces = convexDecomposition(cube);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].points, cube.vertices);
  EXPECT_LT(pieces[0].concavity, 1e-12);
  // A can whose hull only closes the shallow recess of its lid adds too little to be cut.
  const TriMesh can = databaseMesh("soda_can", "shell");
  EXPECT_EQ(convexDecomposition(can).size(), 1u);
  ConvexDecompositionLimits always;
  always.hull_excess = 0;
  EXPECT_GT(convexDecomposition(can, always).size(), 1u) << "with no excess allowed its recess is cut out";
}

TEST(ConvexDecomposition, HandlePiecesAreConvexCoverTheSurfaceAndLeaveTheHoleOpen) {
  const TriMesh handle = databaseMesh("mug", "handle");
  const ConvexDecompositionLimits limits;
  const std::vector<ConvexPiece> pieces = convexDecomposition(handle, limits);
  ASSERT_GT(pieces.size(), 2u);
  double worst = 0;
  for (const ConvexPiece& p : pieces) worst = std::max(worst, p.concavity);
  EXPECT_LE(worst, limits.concavity) << "[m] the budget of " << limits.max_pieces << " pieces ran out first";
  for (const Vec3& v : handle.vertices) {
    bool covered = false;
    for (const ConvexPiece& p : pieces) covered = covered || inBounds(p, v, 1e-12);
    ASSERT_TRUE(covered) << v.transpose();
  }
  // The hole's middle, on the tube's bend centre, is in no piece's bounds.
  const Eigen::AlignedBox3d b = handle.bounds();
  const Vec3 hole(b.max().x() - 0.5 * b.sizes().z(), 0, b.center().z());
  for (const ConvexPiece& p : pieces) EXPECT_FALSE(inBounds(p, hole, 0.0)) << "a piece spans the hole";
  std::printf("handle: %zu pieces, worst concavity %.3g m\n", pieces.size(), worst);
}

TEST(ConvexDecomposition, NotchedBlockSplitsIntoBoxesThatFillItExactly) {
  const TriMesh u = notchedBlock();
  ASSERT_TRUE(analyzeTopology(u).closed());
  ASSERT_NEAR(solidProperties(u).volume, 20e-6, 1e-18) << "[m^3] the U's own volume";
  const std::vector<ConvexPiece> pieces = convexDecomposition(u);
  ASSERT_GE(pieces.size(), 3u);
  double volume = 0;  // the pieces are boxes here: their bounds are their hulls
  for (const ConvexPiece& p : pieces) {
    EXPECT_LT(p.concavity, 1e-12) << "an axis-aligned cut of a U is exactly convex";
    EXPECT_FALSE(inBounds(p, Vec3(0.02, 0.01, 0.015), 0.0)) << "a piece spans the notch";
    Eigen::AlignedBox3d b;
    for (const Vec3& q : p.points) b.extend(q);
    volume += b.volume();
  }
  EXPECT_NEAR(volume, 20e-6, 1e-15) << "[m^3] the pieces neither leave gaps nor overlap";
  std::printf("notched block: %zu pieces\n", pieces.size());
}

TEST(ConvexDecomposition, SameMeshGivesTheSameBits) {
  const TriMesh body = databaseMesh("mug", "body");
  const std::vector<ConvexPiece> a = convexDecomposition(body), b = convexDecomposition(body);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].points, b[i].points);
    EXPECT_EQ(a[i].concavity, b[i].concavity);
  }
  double worst = 0;
  for (const ConvexPiece& p : a) worst = std::max(worst, p.concavity);
  std::printf("mug body: %zu pieces, worst concavity %.3g m\n", a.size(), worst);
}

}  // namespace
}  // namespace graspsim
