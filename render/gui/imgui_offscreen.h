// Dear ImGui drawn off-screen into a CPU image: an OSMesa GL context of the picture's size, an
// ImGui context with fonts, and our GL 3.3 draw-data renderer. Includes ImGui: for .cc files and
// private headers only (a library drawing with it links Dear ImGui privately).
//
// ImGui keeps its current context in one process-wide pointer, so only one OffscreenGui exists at
// a time: the constructor waits on a process-wide mutex, held until destruction. Do slow work
// (3D renders, file reading) before creating one, so parallel callers queue only for the drawing.
//
// What does not depend on the picture (the OSMesa context of its size, the GL renderer, the baked
// fonts) is made once per process and size and kept: a campaign worker draws one report after
// another, and making them again cost more than drawing. Each OffscreenGui still gets a fresh
// ImGui context (no window state carries over), so the pictures are those of a fresh process.
#pragma once

#include <functional>
#include <mutex>
#include <string>

#include <imgui.h>

#include "render/image.h"

namespace graspsim::render::gui {

class ImGuiGlRenderer;
struct GuiBackend;

struct GuiFonts {
  ImFont* regular = nullptr;  // body text
  ImFont* small = nullptr;    // axis ticks, captions
  ImFont* bold = nullptr;     // panel headings, table headers
  ImFont* title = nullptr;    // the page title
  // True when a TrueType font with Greek and symbols was found; otherwise ImGui's built-in
  // ASCII font stands in and labels should fall back to ASCII spellings (see label()).
  bool unicode = false;
  // `fancy` when the font has its glyphs, else `ascii` (e.g. label("ε", "eps")).
  const char* label(const char* fancy, const char* ascii) const { return unicode ? fancy : ascii; }
};

class OffscreenGui {
 public:
  // Throws std::runtime_error when no GL 3.3 context can be made, InputError for a bad size.
  OffscreenGui(int width, int height);
  ~OffscreenGui();
  OffscreenGui(const OffscreenGui&) = delete;
  OffscreenGui& operator=(const OffscreenGui&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  const GuiFonts& fonts() const;
  // A texture for ImGui::Image / ImDrawList::AddImage, valid for this object's lifetime.
  ImTextureID texture(const ImageRGB8& image);

  // Runs `build` (ImGui calls between NewFrame and Render) for two frames, so windows and tables
  // that size themselves from their content settle, then draws the second frame over `background`
  // and returns the picture (row 0 at the top).
  ImageRGB8 draw(const std::function<void()>& build, Rgb8 background = {236, 238, 241});

 private:
  std::unique_lock<std::mutex> lock_;
  GuiBackend* backend_ = nullptr;  // the process's, for this size; used under lock_
  ImGuiContext* imgui_ = nullptr;
  int width_ = 0, height_ = 0;
};

// The report's look: light background, square corners, thin borders, quiet title bars.
void applyReportStyle(ImGuiStyle& style);

}  // namespace graspsim::render::gui
