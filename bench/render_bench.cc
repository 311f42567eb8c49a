// graspsim_bench_render: how long the overhead camera image takes. Prints the median frame time
// of 20 renders of the robot cell at 640x480 after warm-up (plain and report presets), the time to
// build the render scene from a state, and the PNG encode time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

#include "core/io/scene_xml.h"
#include "render/camera.h"
#include "render/png_io.h"
#include "render/renderer.h"

namespace {

using Clock = std::chrono::steady_clock;

// Median wall time [ms] of `runs` calls after `warmup` untimed ones.
double medianMs(const std::function<void()>& f, int warmup = 3, int runs = 20) {
  for (int i = 0; i < warmup; ++i) f();
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = Clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::nth_element(ms.begin(), ms.begin() + runs / 2, ms.end());
  return ms[runs / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace graspsim;
  const std::string scene_path = argc > 1 ? argv[1] : std::string(GRASPSIM_ASSET_DIR) + "/scenes/default.xml";
  try {
    const SceneModelPtr model = loadScene(scene_path);
    const SimState state = makeInitialState(*model);
    const render::CameraView view = render::cameraViewFromSensor(*model, state, "overhead", 640, 480);
    const render::RenderModel render_model(*model);
    render::Renderer renderer;
    render::RenderScene scene = render::makeRenderScene(render_model, *model, state);
    size_t triangles = 0;
    for (const auto& d : scene.drawables) triangles += d.mesh->numTriangles();

    render::RenderedImages images;
    const double scene_ms = medianMs([&] { scene = render::makeRenderScene(render_model, *model, state); });
    const double plain_ms = medianMs([&] { images = renderer.render(scene, view, render::RenderPreset::Plain); });
    const double report_ms = medianMs([&] { renderer.render(scene, view, render::RenderPreset::Report); });
    const double png_ms = medianMs([&] { render::encodePng(images.rgb); });

    std::printf("scene %s: %zu drawables, %zu triangles\n", scene_path.c_str(), scene.drawables.size(), triangles);
    std::printf("OpenGL: %s\n", renderer.glInfo().c_str());
    std::printf("render scene from state:         %8.3f ms (median of 20)\n", scene_ms);
    std::printf("640x480 plain frame (RGB+depth): %8.3f ms (median of 20)\n", plain_ms);
    std::printf("640x480 report frame (3x3 SS, shadows): %8.3f ms (median of 20)\n", report_ms);
    std::printf("PNG encode 640x480 RGB:          %8.3f ms (median of 20)\n", png_ms);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "graspsim_bench_render: %s\n", e.what());
    return 1;
  }
}
