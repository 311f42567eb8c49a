// Line plots drawn with ImDrawList: axes with round ticks, a legend, and labelled vertical
// markers (instants). ImGui::PlotLines has no axes or legend, so reports draw their own.
// Includes ImGui, like imgui_offscreen.h.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "render/gui/imgui_offscreen.h"

namespace graspsim::render::gui {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;  // same length
  ImU32 colour = IM_COL32(0, 0, 0, 255);
  float thickness = 1.5f;
};

struct PlotMarker {
  double x = 0;
  std::string label;
};

struct PlotSpec {
  std::string title_y;  // shown above the y axis, with the unit: "joint angle [°]"
  std::string title_x;  // shown under the x axis' right end: "time [s]"
  std::vector<PlotSeries> series;
  std::vector<PlotMarker> markers;
  std::optional<double> y_min, y_max;  // default: the data's range, widened to round ticks
  float legend_width = 130;            // [px] right of the plot area
};

// Draws into [pos, pos + size) of the current window's draw list.
void drawPlot(const GuiFonts& fonts, ImVec2 pos, ImVec2 size, const PlotSpec& spec);

}  // namespace graspsim::render::gui
