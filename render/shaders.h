// GLSL 3.30 sources of the renderer's two programs: the shading pass and the shadow-map pass.
#pragma once

namespace graspsim::render::shaders {

extern const char* const kShadeVertex;
extern const char* const kShadeFragment;
extern const char* const kShadowVertex;
extern const char* const kShadowFragment;

}  // namespace graspsim::render::shaders
