// Tessellation of every shape and the flat render scene, without GL.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/scene_xml.h"
#include "core/kinematics/forward.h"
#include "render/render_mesh.h"
#include "render/render_scene.h"
#include "render_test_util.h"

namespace graspsim::render {
namespace {

Eigen::AlignedBox3d bounds(const RenderMesh& m) { return boundsInWorld(m, Pose::Identity()); }

// Every triangle is counter-clockwise seen from outside (its geometric normal agrees with the
// vertex normals) and every normal has unit length.
void expectWellFormed(const RenderMesh& m) {
  ASSERT_EQ(m.positions.size(), m.normals.size());
  ASSERT_EQ(m.indices.size() % 3, 0u);
  ASSERT_GT(m.numTriangles(), 0u);
  for (const auto& n : m.normals) EXPECT_NEAR(n.norm(), 1.0, 1e-5);
  for (size_t t = 0; t < m.numTriangles(); ++t) {
    const auto &a = m.positions[m.indices[3 * t]], &b = m.positions[m.indices[3 * t + 1]],
               &c = m.positions[m.indices[3 * t + 2]];
    const Eigen::Vector3f face = (b - a).cross(c - a);
    ASSERT_GT(face.norm(), 0) << "degenerate triangle " << t;
    const Eigen::Vector3f avg = m.normals[m.indices[3 * t]] + m.normals[m.indices[3 * t + 1]] + m.normals[m.indices[3 * t + 2]];
    EXPECT_GT(face.dot(avg), 0) << "triangle " << t << " is wound inwards";
  }
}

// Volume enclosed by a closed, outward-wound mesh (divergence theorem).
double volume(const RenderMesh& m) {
  double v = 0;
  for (size_t t = 0; t < m.numTriangles(); ++t) {
    const Eigen::Vector3d a = m.positions[m.indices[3 * t]].cast<double>(), b = m.positions[m.indices[3 * t + 1]].cast<double>(),
                          c = m.positions[m.indices[3 * t + 2]].cast<double>();
    v += a.dot(b.cross(c)) / 6;
  }
  return v;
}

TEST(RenderMesh, BoxHasFlatFacesAndItsFullSize) {
  const RenderMesh m = tessellateBox(Vec3(0.2, 0.1, 0.04));
  expectWellFormed(m);
  EXPECT_EQ(m.numTriangles(), 12u);
  EXPECT_TRUE(bounds(m).max().isApprox(Vec3(0.1, 0.05, 0.02), 1e-6));
  EXPECT_NEAR(volume(m), 0.2 * 0.1 * 0.04, 1e-9);
}

TEST(RenderMesh, SphereCylinderCapsuleMatchTheirShapes) {
  const int n = 64;
  const RenderMesh s = tessellateSphere(0.05, n);
  expectWellFormed(s);
  EXPECT_NEAR(bounds(s).max().z(), 0.05, 1e-7);
  EXPECT_NEAR(volume(s) / (4.0 / 3 * kPi * std::pow(0.05, 3)), 1.0, 0.01);

  const RenderMesh c = tessellateCylinder(0.03, 0.1, n);
  expectWellFormed(c);
  EXPECT_NEAR(bounds(c).max().z(), 0.05, 1e-7);
  EXPECT_NEAR(bounds(c).min().z(), -0.05, 1e-7);
  EXPECT_NEAR(volume(c) / (kPi * 0.03 * 0.03 * 0.1), 1.0, 0.005);

  const RenderMesh k = tessellateCapsule(0.014, 0.0865, n);
  expectWellFormed(k);
  EXPECT_NEAR(bounds(k).max().z(), 0.0865 / 2 + 0.014, 1e-7);
  const double capsule_volume = kPi * 0.014 * 0.014 * 0.0865 + 4.0 / 3 * kPi * std::pow(0.014, 3);
  EXPECT_NEAR(volume(k) / capsule_volume, 1.0, 0.01);
}

TEST(RenderMesh, TriMeshKeepsCreasesAndSmoothsCurves) {
  // A unit cube as a TriMesh with shared corners: creases at 90 degrees must stay flat-shaded.
  TriMesh cube;
  for (int i = 0; i < 8; ++i) cube.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const RenderMesh m = tessellateTriMesh(cube, 0.7);
  expectWellFormed(m);
  for (size_t t = 0; t < m.numTriangles(); ++t) {
    const auto &a = m.positions[m.indices[3 * t]], &b = m.positions[m.indices[3 * t + 1]], &c = m.positions[m.indices[3 * t + 2]];
    const Eigen::Vector3f face = (b - a).cross(c - a).normalized();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.normals[m.indices[3 * t + k]].dot(face), 1.0f, 1e-5f);
  }
  EXPECT_NEAR(volume(m), 1.0, 1e-6);
  // A degenerate triangle is dropped rather than given a NaN normal.
  cube.triangles.push_back({0, 0, 1});
  EXPECT_EQ(tessellateTriMesh(cube, 0.7).numTriangles(), 12u);
}

TEST(RenderScene, OneDrawablePerGeometryAtItsWorldPoseAndSharedMeshes) {
  const std::string xml = test::sceneWithCamera(
      "fx=\"500\"", "pos=\"0 0 1\" rpy=\"3.14159265358979 0 0\"",
      "<body name=\"base\" kind=\"kinematic\" pos=\"0.1 0 0\">"
      "  <geom type=\"box\" size=\"0.1 0.1 0.1\" color=\"1 0 0\"/>"
      "  <geom type=\"box\" size=\"0.1 0.1 0.1\" pos=\"0 0 0.2\"/>"
      "  <body name=\"link\" kind=\"kinematic\" pos=\"0 0 0.3\">"
      "    <joint name=\"j\" type=\"revolute\" axis=\"0 0 1\" lower=\"-3\" upper=\"3\"/>"
      "    <geom type=\"capsule\" radius=\"0.02\" length=\"0.1\" pos=\"0.05 0 0\"/>"
      "  </body>"
      "</body>");
  const SceneModelPtr model = loadSceneString(xml, "scene.xml", ".");
  SimState state = makeInitialState(*model);
  state.q[model->joint("j")] = kPi / 2;
  forwardKinematics(*model, state);
  const RenderModel render_model(*model);
  const RenderScene scene = makeRenderScene(render_model, *model, state);
  ASSERT_EQ(scene.drawables.size(), 3u);
  EXPECT_EQ(scene.drawables[0].mesh, scene.drawables[1].mesh);  // equal boxes share one mesh
  EXPECT_FLOAT_EQ(scene.drawables[0].color.r, 1.0f);
  EXPECT_TRUE(scene.drawables[1].X_WG.translation().isApprox(Vec3(0.1, 0, 0.2)));
  // The capsule's offset turns with the joint: +x of the link is world +y at 90 degrees.
  EXPECT_TRUE(scene.drawables[2].X_WG.translation().isApprox(Vec3(0.1, 0.05, 0.3), 1e-12));
  EXPECT_TRUE(scene.up_W.isApprox(Vec3::UnitZ()));
  EXPECT_NEAR(scene.bounds_W.min().z(), -0.05, 1e-6);
  EXPECT_NEAR(scene.bounds_W.max().z(), 0.3 + 0.05 + 0.02, 1e-6);  // the capsule stands along z
}

}  // namespace
}  // namespace graspsim::render
