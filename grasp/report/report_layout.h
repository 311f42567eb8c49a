// Where things are on a trial report, in pixels of the report image (x right, y down), so tests
// and tools can look at one panel (e.g. check a tactile heatmap is not uniform) without guessing.
#pragma once

#include <string>
#include <vector>

#include "render/gui/pixel_rect.h"

namespace graspsim::report {

// The report speaks in the drawing toolkit's rectangles.
using render::gui::PixelRect;

// The report's fixed size: legible when printed on A4 landscape or shown on a laptop screen.
constexpr int kTrialReportWidth = 1600, kTrialReportHeight = 1200;

struct TrialReportLayout {
  // Panels (window borders included), top to bottom, left to right.
  PixelRect header;      // title, outcome, engine, seed
  PixelRect camera;      // overhead camera image with the extracted contour
  PixelRect top_view;    // bounding volume, chosen approach, best rejected candidates
  PixelRect metrics;     // the metrics table
  std::vector<PixelRect> snapshots;  // 3D views at first touch / grasp / after lift
  PixelRect tactile;     // the six pads at the same instants
  PixelRect curves;      // joint angles and finger forces over time

  // Filled while drawing. tactile_cells[i][p]: the heatmap of pad p (recording header order) at
  // instant i (tactile_instants[i]); an empty rect when the pad was not drawn.
  std::vector<std::string> tactile_instants;
  std::vector<std::vector<PixelRect>> tactile_cells;
  PixelRect colour_bar;  // the pressure scale's gradient
};

// The panel rectangles (the tactile_* fields and colour_bar are left empty).
TrialReportLayout trialReportPanels();

}  // namespace graspsim::report
