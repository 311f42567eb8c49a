#include "render/shaders.h"

namespace graspsim::render::shaders {

// Positions are carried to the world in the vertex shader; every matrix comes from the CPU in
// double precision, cast once. Camera z is passed on for the metric depth output.
const char* const kShadeVertex = R"glsl(
#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_world_from_geom;
uniform mat3 u_world_rot_geom;
uniform mat4 u_clip_from_world;
uniform mat4 u_camera_from_world;
uniform mat4 u_light_from_world;
uniform float u_normal_offset;  // [m] shadow lookup moved off the surface against acne
out vec3 v_normal_W;
out vec3 v_p_C;
out vec3 v_p_L;
void main() {
  vec4 p_W = u_world_from_geom * vec4(a_position, 1.0);
  vec3 n_W = u_world_rot_geom * a_normal;
  gl_Position = u_clip_from_world * p_W;
  v_p_C = (u_camera_from_world * p_W).xyz;
  v_normal_W = n_W;
  v_p_L = (u_light_from_world * vec4(p_W.xyz + u_normal_offset * n_W, 1.0)).xyz;
}
)glsl";

// Lambert with directional lights (render_options.h states the formula). The normal is turned to
// face the camera so open meshes and inside walls are lit like outside ones.
const char* const kShadeFragment = R"glsl(
#version 330 core
in vec3 v_normal_W;
in vec3 v_p_C;
in vec3 v_p_L;
uniform vec3 u_color;
uniform float u_ambient;
uniform float u_headlight;
uniform float u_key;
uniform vec3 u_headlight_dir_W;  // towards the camera, along the optical axis
uniform vec3 u_key_dir_W;        // towards the key light
uniform mat3 u_world_rot_camera;
uniform bool u_shadows;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_texel;  // 1 / shadow map size
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_depth;

float keyVisibility() {
  if (!u_shadows) return 1.0;
  vec3 t = v_p_L * 0.5 + 0.5;  // orthographic light: NDC to texture coordinates and depth
  if (any(lessThan(t, vec3(0.0))) || any(greaterThan(t, vec3(1.0)))) return 1.0;
  // Four bilinear comparisons half a texel off the centre: each compares 2 x 2 texels, so together
  // they cover a 3 x 3-texel footprint, weighted towards its middle. Nine whole-texel taps (4 x 4
  // texels) looked the same in reports for more than twice the lookups.
  float sum = 0.0;
  for (int dy = 0; dy <= 1; ++dy)
    for (int dx = 0; dx <= 1; ++dx)
      sum += texture(u_shadow_map, vec3(t.xy + (vec2(dx, dy) - 0.5) * u_shadow_texel, t.z));
  return sum / 4.0;
}

void main() {
  vec3 n = normalize(v_normal_W);
  vec3 to_camera_W = -(u_world_rot_camera * normalize(v_p_C));
  if (dot(n, to_camera_W) < 0.0) n = -n;
  float light = u_ambient + u_headlight * max(0.0, dot(n, u_headlight_dir_W));
  if (u_key > 0.0) light += u_key * max(0.0, dot(n, u_key_dir_W)) * keyVisibility();
  o_color = vec4(u_color * min(light, 1.0), 1.0);
  o_depth = v_p_C.z;
}
)glsl";

const char* const kShadowVertex = R"glsl(
#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_light_from_geom;
void main() { gl_Position = u_light_from_geom * vec4(a_position, 1.0); }
)glsl";

const char* const kShadowFragment = R"glsl(
#version 330 core
void main() {}
)glsl";

}  // namespace graspsim::render::shaders
