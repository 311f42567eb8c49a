// The back-projected blob contour against the true footprint: the object's silhouette projected
// through the camera centre onto the table, computed here independently (no OpenGL) by
// rasterising the centrally projected mesh triangles on a fine grid.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/scene_xml.h"
#include "core/kinematics/forward.h"
#include "grasp/trial/object_scene.h"
#include "grasp/trial/perception.h"
#include "grasp/trial/support_modes.h"
#include "grasp/vision/object_blob.h"
#include "render/render_scene.h"
#include "render/renderer.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

struct Footprint {
  double area = 0;
  Vec2 centroid = Vec2::Zero();
};

// Union of the object's triangles projected from camera centre C onto z = 0, on a 0.25 mm grid,
// with holes filled.
Footprint trueFootprint(const SceneModel& m, const SimState& s, int body, const Vec3& C) {
  std::vector<std::array<Vec2, 3>> tris;
  Eigen::AlignedBox2d box;
  const Pose& X_WB = s.X_WF[m.bodies[body].frame];
  for (const Geometry& g : m.bodies[body].geometries) {
    const auto& mesh = *std::get<MeshShape>(g.shape).mesh;
    std::vector<Vec2> proj;
    for (const Vec3& v : mesh.vertices) {
      const Vec3 p = X_WB * g.X_BG * v;
      const Vec3 q = C + (p - C) * (C.z() / (C.z() - p.z()));
      proj.push_back(q.head<2>());
      box.extend(proj.back());
    }
    for (const auto& t : mesh.triangles) tris.push_back({proj[t[0]], proj[t[1]], proj[t[2]]});
  }
  const double cell = 0.00025;
  const int nx = static_cast<int>(box.sizes().x() / cell) + 2, ny = static_cast<int>(box.sizes().y() / cell) + 2;
  std::vector<char> hit(static_cast<size_t>(nx) * ny, 0);
  for (const auto& t : tris) {
    Eigen::AlignedBox2d tb;
    for (const auto& p : t) tb.extend(p);
    const int x0 = static_cast<int>((tb.min().x() - box.min().x()) / cell), x1 = static_cast<int>((tb.max().x() - box.min().x()) / cell) + 1;
    const int y0 = static_cast<int>((tb.min().y() - box.min().y()) / cell), y1 = static_cast<int>((tb.max().y() - box.min().y()) / cell) + 1;
    const double area2 = cross2(t[1] - t[0], t[2] - t[0]);
    if (std::abs(area2) < 1e-16) continue;
    for (int iy = std::max(0, y0); iy <= std::min(ny - 1, y1); ++iy) {
      for (int ix = std::max(0, x0); ix <= std::min(nx - 1, x1); ++ix) {
        const Vec2 p = box.min() + Vec2((ix + 0.5) * cell, (iy + 0.5) * cell);
        const double a = cross2(t[1] - t[0], p - t[0]), b = cross2(t[2] - t[1], p - t[1]), c = cross2(t[0] - t[2], p - t[2]);
        if ((a >= 0 && b >= 0 && c >= 0) || (a <= 0 && b <= 0 && c <= 0)) hit[static_cast<size_t>(iy) * nx + ix] = 1;
      }
    }
  }
  // The blob's outline is its outer boundary, so holes (a mug's handle loop seen from above) are
  // part of the footprint: everything not reachable from the grid's border counts.
  std::vector<char> outside(hit.size(), 0);
  std::vector<int> stack;
  for (int ix = 0; ix < nx; ++ix) stack.push_back(ix), stack.push_back((ny - 1) * nx + ix);
  for (int iy = 0; iy < ny; ++iy) stack.push_back(iy * nx), stack.push_back(iy * nx + nx - 1);
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    if (outside[k] || hit[k]) continue;
    outside[k] = 1;
    const int ix = k % nx, iy = k / nx;
    if (ix > 0) stack.push_back(k - 1);
    if (ix + 1 < nx) stack.push_back(k + 1);
    if (iy > 0) stack.push_back(k - nx);
    if (iy + 1 < ny) stack.push_back(k + nx);
  }
  for (size_t k = 0; k < hit.size(); ++k) hit[k] = !outside[k];
  Footprint f;
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix)
      if (hit[static_cast<size_t>(iy) * nx + ix]) {
        f.area += cell * cell;
        f.centroid += box.min() + Vec2((ix + 0.5) * cell, (iy + 0.5) * cell);
      }
  f.centroid /= f.area / (cell * cell);
  return f;
}

TEST(ObjectBlob, BackProjectedContourMatchesTrueFootprintForEveryObjectInEverySupportMode) {
  render::Renderer renderer;
  const std::string assets = GRASPSIM_ASSET_DIR;
  for (const std::string& object : databaseObjects(assets)) {
    ObjectSource source;
    source.name = object;
    const ObjectScene scene = buildObjectScene(assets, source);
    const auto model = scene.model;
    const int body = scene.object_body;
    const render::RenderModel rmodel(*model);
    int k = 0;
    // Each of the object's (up to) three most probable support modes, as the trials use them.
    const std::vector<SupportMode> modes = supportModes(scene);
    for (const SupportMode& mode : std::vector<SupportMode>(modes.begin(), modes.begin() + std::min<size_t>(3, modes.size()))) {
      const Pose& X = mode.X_WB;
      SimState s = makeInitialState(*model);
      setFloatingPose(*model, s, model->bodies[body].frame, X);
      const Perception seen = perceive(renderer, rmodel, *model, s, body);
      const render::CameraView& cam = seen.camera;
      const ObjectBlob& blob = seen.blob;
      ASSERT_TRUE(blob.found) << object << " pose " << k << ": " << blob.problem;
      const Footprint truth = trueFootprint(*model, s, body, cam.X_WC.translation());
      const double area_err = std::abs(blob.contour.area() - truth.area) / truth.area;
      const double centroid_err = (blob.contour.centroid() - truth.centroid).norm();
      EXPECT_LT(area_err, 0.03) << object << " pose " << k << ": area " << blob.contour.area() << " vs " << truth.area;
      EXPECT_LT(centroid_err, 0.002) << object << " pose " << k;
      ++k;
    }
  }
}

}  // namespace
}  // namespace graspsim
