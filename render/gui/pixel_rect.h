// A rectangle in pixels of a picture (x right, y down from the top-left corner): where panels
// and cells are drawn, so tests and tools can look at one part of a picture without guessing.
// Plain C++ (no ImGui).
#pragma once

namespace graspsim::render::gui {

struct PixelRect {
  int x = 0, y = 0, w = 0, h = 0;  // [px] top-left corner and size
  bool empty() const { return w <= 0 || h <= 0; }
  int right() const { return x + w; }
  int bottom() const { return y + h; }
};

}  // namespace graspsim::render::gui
