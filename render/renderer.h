// Draws a RenderScene as seen by a CameraView into plain CPU images (colour and metric depth).
//
// Deterministic: the same scene, view and options give bit-identical images (Mesa's llvmpipe
// rasterises in a fixed order per tile; no time or randomness enters). Headless: OSMesa, no
// display. Physics never depends on this; a missing or broken GL shows up as an exception here.
#pragma once

#include <memory>
#include <string>

#include "render/camera.h"
#include "render/image.h"
#include "render/render_options.h"
#include "render/render_scene.h"

namespace graspsim::render {

// Images larger than this many pixels are refused (colour, depth and GL buffers need ~16 bytes a
// pixel); supersampling is reduced (down to none) to stay within it and kMaxImageSide.
constexpr long long kMaxImagePixels = 1LL << 26;

struct RenderedImages {
  ImageRGB8 rgb;
  ImageDepth depth;  // camera z [m]; kNoDepth (+inf) where no surface lies between near and far; empty
                     // when RenderOptions::read_depth is off
  int supersampling = 1;  // what was actually used
};

class Renderer {
 public:
  // Creates the off-screen GL context and the shader programs; std::runtime_error if impossible.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Throws InputError for a bad view size or options, std::runtime_error on a GL failure.
  // Meshes are uploaded on first use and kept while their RenderMesh lives.
  RenderedImages render(const RenderScene& scene, const CameraView& view, const RenderOptions& options);
  RenderedImages render(const RenderScene& scene, const CameraView& view, RenderPreset preset = RenderPreset::Plain) {
    return render(scene, view, presetOptions(preset));
  }

  // E.g. "4.5 (Core Profile) Mesa 22.3.6 / llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string glInfo() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspsim::render
