// A minimal Dear ImGui renderer for an OpenGL 3.3 core context (the OSMesa contexts of
// render/osmesa_context.h): one shader, one vertex array, textured triangles with scissor.
//
// Why our own: the OpenGL3 backend shipped with libimgui-dev loads libGL.so by itself and so
// never reaches an OSMesa context, and the OpenGL2 backend needs the fixed-function pipeline,
// which a core context does not have. Internal to render/gui (only imgui_offscreen.cc includes it).
#pragma once

#include <vector>

#include <imgui.h>

#include "render/gl_api.h"
#include "render/image.h"

namespace graspsim::render::gui {

class ImGuiGlRenderer {
 public:
  // The GL context that will draw must be current; throws std::runtime_error on a GL failure.
  ImGuiGlRenderer();
  // The same context must be current again (GL objects are deleted here).
  ~ImGuiGlRenderer();
  ImGuiGlRenderer(const ImGuiGlRenderer&) = delete;
  ImGuiGlRenderer& operator=(const ImGuiGlRenderer&) = delete;

  // Textures live until the renderer is destroyed or dropTexturesFrom drops them. Linear
  // filtering: images may be shown scaled.
  ImTextureID uploadRgba(const unsigned char* rgba, int width, int height);
  ImTextureID uploadRgb(const ImageRGB8& image);
  // How many textures are alive, and deleting all but the first `count` (the context must be
  // current): a renderer kept from picture to picture keeps its font texture, not the pictures'.
  size_t textureCount() const { return textures_.size(); }
  void dropTexturesFrom(size_t count);

  // Draws into the bound framebuffer (fb_width x fb_height, ImGui's display size); ImGui's y axis
  // points down, GL's up, so the picture lands upside down in memory (row 0 = bottom row).
  void render(const ImDrawData& data, int fb_width, int fb_height);

 private:
  ImTextureID upload(const void* pixels, int width, int height, GLenum format);
  GLuint program_ = 0, vao_ = 0, vbo_ = 0, ebo_ = 0;
  GLint u_projection_ = -1, u_texture_ = -1;
  std::vector<GLuint> textures_;
};

}  // namespace graspsim::render::gui
