// The 3D scanner (ray casts against collision geometry) and the camera (OpenGL depth) must agree
// where both see the same scene through the same pinhole. Boxes only: the renderer tessellates
// curved primitives (a 5 cm sphere differs from the exact ray cast by ~1.7 mm at its rim).
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/scene_xml.h"
#include "core/sensors/ray_cast.h"
#include "render/camera.h"
#include "render/render_scene.h"
#include "render/renderer.h"

namespace graspsim {
namespace {

TEST(ScannerVsCamera, DepthImagesAgreeWithinAMillimetre) {
  // Same 64 x 48 grid: the camera's fovy 0.6 rad and the scanner's fov_y 0.6; fx = fy for both.
  const double fy = 24.0 / std::tan(0.3);
  const double fov_x = 2 * std::atan(32.0 / fy);
  auto m = loadSceneString(R"(<graspsim>
    <body name="table" kind="fixed"><geom type="box" size="1 1 0.1" pos="0 0 -0.05"/></body>
    <body name="tilted" kind="rigid" density="1000" pos="0.05 0.03 0.05" rpy="0.3 0.5 0.2"><geom type="box" size="0.07 0.04 0.05"/></body>
    <body name="box" kind="rigid" density="1000" pos="-0.08 -0.04 0.04" rpy="0 0 0.4"><geom type="box" size="0.06 0.05 0.08"/></body>
    <frame name="eye" pos="0 0 0.6" rpy="3.14159265358979 0 0">
      <sensor name="cam" kind="camera" width="64" height="48" fovy="0.6" near="0.05" far="3"/>
      <sensor name="scan" kind="scanner3d" width="64" height="48" fov_x=")" + std::to_string(fov_x) + R"(" fov_y="0.6" max_range="3"/>
    </frame>
  </graspsim>)");
  SimState s = makeInitialState(*m);
  render::Renderer renderer;
  const auto view = render::cameraViewFromSensor(*m, s, "cam");
  const auto images = renderer.render(render::makeRenderScene(*m, s), view);
  const auto scan = readScanner3D(*m, s, m->sensor("scan"));
  int compared = 0, object_pixels = 0;
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      const double a = images.depth.at(u, v), b = scan[static_cast<size_t>(v) * 64 + u];
      if (!std::isfinite(a) || std::isnan(b)) continue;
      // Pixels on a silhouette edge may see different surfaces; compare where both are clearly on one.
      if (std::abs(a - b) > 0.01) continue;
      EXPECT_NEAR(a, b, 0.001) << u << "," << v;
      ++compared;
      object_pixels += b < 0.59;
    }
  }
  EXPECT_GT(compared, 64 * 48 * 9 / 10);
  EXPECT_GT(object_pixels, 100);
}

}  // namespace
}  // namespace graspsim
