// graspsim render SCENE --camera NAME --out IMG.png [--depth D.png] [--width W --height H] [--preset P]:
// an off-screen image of a scene at its initial state, as the named camera sees it.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/io/scene_xml.h"
#include "core/scene/state.h"
#include "render/camera.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "app/commands.h"

namespace graspsim::cli {

namespace {

struct RenderArgs {
  std::string scene, camera, out, depth, preset = "plain";
  std::vector<std::string> allowed_dirs;
  int width = 0, height = 0;
};

// The named camera, or the scene's only camera when no name is given.
std::string chooseCamera(const SceneModel& model, const std::string& requested) {
  if (!requested.empty()) return requested;
  std::vector<std::string> cameras;
  for (const auto& s : model.sensors)
    if (s.kind == SensorKind::Camera) cameras.push_back(s.name);
  if (cameras.size() == 1) return cameras.front();
  throw InputError(SourceLoc{"--camera", 0}, cameras.empty() ? "the scene declares no camera"
                                                             : "the scene has several cameras; name one");
}

// Checked before rendering so a typo costs no render time, and reported as bad input (exit 2).
void checkOutputFolder(const std::string& path, const char* option) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throw InputError(SourceLoc{option, 0}, "folder '" + parent.string() + "' of '" + path + "' does not exist");
}

int runRender(const RenderArgs& a) {
  const render::RenderPreset preset = render::parseRenderPreset(a.preset);
  checkOutputFolder(a.out, "--out");
  if (!a.depth.empty()) checkOutputFolder(a.depth, "--depth");
  SceneModelPtr model = loadScene(a.scene, sceneLoadOptions(a.allowed_dirs));
  const SimState state = makeInitialState(*model);
  const render::CameraView view =
      render::cameraViewFromSensor(*model, state, chooseCamera(*model, a.camera), a.width, a.height);
  render::Renderer renderer;
  const render::RenderedImages images = renderer.render(render::makeRenderScene(*model, state), view, preset);
  render::writePng(a.out, images.rgb);
  std::cout << "wrote " << a.out << " (" << images.rgb.width << "x" << images.rgb.height << ", camera '" << view.name
            << "', preset " << render::renderPresetName(preset) << ")\n";
  if (!a.depth.empty()) {
    render::writeDepthPng(a.depth, images.depth);
    float lo = render::kNoDepth, hi = 0;
    for (float d : images.depth.data)
      if (std::isfinite(d)) lo = std::min(lo, d), hi = std::max(hi, d);
    std::cout << "wrote " << a.depth << " (16-bit depth in mm, 0 = nothing seen";
    if (hi > 0) std::cout << "; seen " << lo << " .. " << hi << " m";
    std::cout << ")\n";
  }
  return 0;
}

}  // namespace

Runner addRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render a scene off-screen (no display needed) as one of its cameras "
                                           "sees it at the initial state; PNG colour and optional 16-bit depth.");
  auto a = std::make_shared<RenderArgs>();
  cmd->add_option("SCENE", a->scene, "Scene XML file (see docs/scene-format.md)")->required();
  cmd->add_option("--camera", a->camera, "Camera sensor name (default: the scene's only camera)");
  cmd->add_option("--out", a->out, "Colour image to write (.png)")->required();
  cmd->add_option("--depth", a->depth, "Also write depth along the optical axis, 16-bit PNG in millimetres, 0 = none");
  cmd->add_option("--width", a->width, "Image width in pixels (default: the camera's; intrinsics are scaled)")
      ->check(CLI::Range(1, render::kMaxImageSide));
  cmd->add_option("--height", a->height, "Image height in pixels (alone: keeps the aspect ratio)")
      ->check(CLI::Range(1, render::kMaxImageSide));
  cmd->add_option("--preset", a->preset, "plain (camera: no shadows/AA, facing surfaces show their exact colour) "
                                         "or report (shadows, anti-aliasing)")
      ->check(CLI::IsMember({"plain", "report"}))
      ->capture_default_str();
  addAllowPathOption(cmd, a->allowed_dirs);
  return [a]() { return runRender(*a); };
}

}  // namespace graspsim::cli
