// How an image is shaded. Two presets cover the uses we have: "plain" for the simulated camera
// that vision reads, and "report" for pictures people look at.
//
// Shading (both presets): colour = declared colour x min(1, ambient + sum over lights of
// diffuse_i * max(0, n . l_i) * shadow_i), where n is the surface normal turned towards the
// camera (open meshes show both sides), l_i the unit direction towards light i, and shadow_i 1
// when lit, 0 in shadow (in between at a shadow's edge: the shadow map is filtered over 3 x 3
// texels). Lights are directional, so flat surfaces shade uniformly.
//
// plain: ambient 0.3 and a headlight of 0.7 pointing along the optical axis, no shadows, no
// anti-aliasing. A surface facing the camera (n = -optical axis) therefore renders exactly its
// declared colour (factor 1.0), which is what vision relies on to find objects by colour; walls
// seen edge-on darken towards 0.3 x colour. Background black.
// report: ambient 0.3, a key light 0.55 from above-left-behind the viewer (casting shadows through a
// shadow map) and a 0.3 headlight fill; 3x3 supersampling for anti-aliasing. Background light grey.
#pragma once

#include <string>

#include "core/common/math.h"
#include "core/scene/geometry.h"

namespace graspsim::render {

enum class RenderPreset { Plain, Report };

struct RenderOptions {
  double ambient = 0.3;   // factor applied everywhere
  double headlight = 0.7; // diffuse light along the camera's optical axis (no shadows)
  double key_light = 0.0; // diffuse light from key_direction, shadowed if `shadows`
  // Towards the key light, in a frame tied to the camera and the ground: x the camera's right and
  // y its viewing direction, both laid flat on the ground plane (for a camera looking straight
  // down, y is the image's up), z up (against gravity). Normalised when used. The default puts the
  // light above, to the left and behind the viewer, as a photographer would.
  Vec3 key_direction{-0.4, -0.5, 1.0};
  bool shadows = false;
  int shadow_map_size = 2048;  // [texels] per side of the key light's shadow map
  // Each pixel averages supersampling^2 samples (1..5). Depth is taken from the centre sample,
  // which lies exactly on the pixel centre when supersampling is odd, so depth stays exact and
  // unblurred; an even supersampling (2: 4 samples, 9 at 3) is only for renders without depth.
  int supersampling = 1;
  Rgba background{0, 0, 0, 1};
  // Read the depth image back (RenderedImages::depth). Off for pictures only people look at: the
  // colour image is the same, the depth stays empty and its read-back (a float per sample) is saved.
  bool read_depth = true;

  // Throws InputError naming the bad field.
  void validate() const;
};

RenderOptions presetOptions(RenderPreset preset);
// "plain" / "report"; InputError listing the valid names otherwise.
RenderPreset parseRenderPreset(const std::string& name);
const char* renderPresetName(RenderPreset preset);

}  // namespace graspsim::render
