#include "render/render_options.h"

#include <cmath>

#include "core/common/error.h"

namespace graspsim::render {

void RenderOptions::validate() const {
  auto fail = [](const std::string& message) { throw InputError(SourceLoc{"render options", 0}, message); };
  for (double f : {ambient, headlight, key_light})
    if (!(f >= 0 && f <= 10)) fail("light factors must be in [0, 10]");
  if (!key_direction.allFinite() || key_direction.norm() == 0) fail("key_direction must be a finite non-zero vector");
  if (shadow_map_size < 16 || shadow_map_size > 8192) fail("shadow_map_size must be in 16..8192");
  if (supersampling < 1 || supersampling > 5) fail("supersampling must be in 1..5");
  if (read_depth && supersampling % 2 == 0)
    fail("supersampling must be 1, 3 or 5 when the depth image is read (depth is each pixel's centre sample)");
  for (float c : {background.r, background.g, background.b})
    if (!(c >= 0 && c <= 1)) fail("background colour channels must be in [0, 1]");
}

RenderOptions presetOptions(RenderPreset preset) {
  RenderOptions o;
  if (preset == RenderPreset::Report) {
    o.ambient = 0.3;
    o.headlight = 0.3;
    o.key_light = 0.55;
    o.shadows = true;
    o.supersampling = 3;
    o.background = Rgba{0.86f, 0.88f, 0.9f, 1.0f};
  }
  return o;
}

RenderPreset parseRenderPreset(const std::string& name) {
  if (name == "plain") return RenderPreset::Plain;
  if (name == "report") return RenderPreset::Report;
  throw InputError(SourceLoc{"render preset", 0}, "unknown preset '" + name + "' (use 'plain' or 'report')");
}

const char* renderPresetName(RenderPreset preset) { return preset == RenderPreset::Report ? "report" : "plain"; }

}  // namespace graspsim::render
