// The tactile pads as heatmaps at the report's instants. Each finger is drawn as on the hand:
// distal pad above proximal pad, fingertip up; one colour scale for every pad and instant, so
// colours compare across the panel.
#include <algorithm>
#include <cmath>

#include "grasp/report/trial_panels.h"
#include "render/gui/axis_ticks.h"
#include "render/gui/colormap.h"
#include "render/gui/gui_widgets.h"

namespace graspsim::report {

using namespace render::gui;
using json = nlohmann::json;

namespace {

constexpr float kPadGap = 4, kFingerGap = 12, kInstantGap = 30, kBarWidth = 92;
constexpr double kMinScaleKPa = 1.0;  // an almost untouched hand should not look saturated

struct Pad {
  int index = 0;  // in the recording header
  std::string name;
  int rows = 0, cols = 0;
};

struct FingerStack {
  std::string label;
  int finger = -1;          // 0..2 for the SDH's fingers
  std::vector<Pad> pads;    // top (distal) first
  int rowsTotal() const {
    int n = 0;
    for (const auto& p : pads) n += p.rows;
    return n;
  }
  int colsMax() const {
    int n = 0;
    for (const auto& p : pads) n = std::max(n, p.cols);
    return n;
  }
};

// Pads grouped per finger (f1, f2, thumb), any other pad on its own, distal above proximal.
std::vector<FingerStack> stacks(const json& header) {
  std::vector<FingerStack> out(3);
  for (int f = 0; f < 3; ++f) out[f].finger = f, out[f].label = kFingerNames[f];
  std::vector<FingerStack> others;
  const json pads = header.value("tactile", json::array());
  for (size_t k = 0; k < pads.size(); ++k) {
    Pad p;
    p.index = static_cast<int>(k);
    p.name = pads[k].value("name", std::string());
    p.rows = pads[k].value("rows", 0);
    p.cols = pads[k].value("cols", 0);
    if (p.rows <= 0 || p.cols <= 0) continue;
    const int f = fingerOf(p.name);
    if (f < 0) {
      others.push_back(FingerStack{p.name, -1, {p}});
      continue;
    }
    auto& list = out[f].pads;
    // Distal first: it is nearer the fingertip, drawn on top.
    if (p.name.find("distal") != std::string::npos) list.insert(list.begin(), p);
    else list.push_back(p);
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const FingerStack& s) { return s.pads.empty(); }), out.end());
  out.insert(out.end(), others.begin(), others.end());
  return out;
}

// Where the heatmaps go: every instant's finger stacks side by side, then the colour bar.
struct TactileGrid {
  float cell = 0;     // [px] side of one tactile cell: the largest whole number that fits
  float group_w = 0;  // [px] one instant's finger stacks
  float x_start = 0;  // [px] left edge of the first instant's group
  float pads_y = 0;   // [px] top of the pads, under the instant's title
  float foot_y = 0;   // [px] finger names and forces, under the tallest stack
};

TactileGrid tactileGrid(const GuiFonts& fonts, const std::vector<FingerStack>& fingers, size_t instants, ImVec2 at,
                        ImVec2 avail) {
  const float fs = fonts.small->FontSize, label_h = fonts.regular->FontSize + 6, foot_h = 2 * fs + 8;
  int cols_total = 0, rows_max = 0, pads_max = 1;
  for (const auto& s : fingers) {
    cols_total += s.colsMax();
    rows_max = std::max(rows_max, s.rowsTotal());
    pads_max = std::max(pads_max, int(s.pads.size()));
  }
  const float n = float(instants), g = float(fingers.size());
  const float width_for_cells = avail.x - kBarWidth - (n - 1) * kInstantGap - n * (g - 1) * kFingerGap;
  const float height_for_cells = avail.y - label_h - foot_h - (pads_max - 1) * kPadGap;
  TactileGrid grid;
  grid.cell = std::clamp(std::floor(std::min(width_for_cells / (n * cols_total), height_for_cells / rows_max)), 2.0f, 14.0f);
  for (const auto& s : fingers) grid.group_w += s.colsMax() * grid.cell;
  grid.group_w += (g - 1) * kFingerGap;
  const float used_w = n * grid.group_w + (n - 1) * kInstantGap;
  grid.x_start = at.x + std::max(0.0f, 0.5f * (avail.x - kBarWidth - used_w));
  grid.pads_y = at.y + label_h;
  grid.foot_y = grid.pads_y + rows_max * grid.cell + (pads_max - 1) * kPadGap + 4;
  return grid;
}

// The largest cell pressure [Pa] at the instants shown.
double maxPressure(const Recording& rec, const std::vector<const ReportInstant*>& shown) {
  double max_pa = 0;
  for (const auto* i : shown)
    for (const auto& pad : rec.frames[i->frame].tactile)
      for (float v : pad) max_pa = std::max(max_pa, double(v));
  return max_pa;
}

// One pad's heatmap with its top-left corner at (x, y), fingertip up; returns where it is.
PixelRect drawPad(ImDrawList* draw, const Pad& pad, const RecordedFrame& frame, float x, float y, float c,
                  double scale_kpa) {
  const bool has = pad.index < int(frame.tactile.size()) && int(frame.tactile[pad.index].size()) == pad.rows * pad.cols;
  for (int i = 0; i < pad.rows; ++i)
    for (int j = 0; j < pad.cols; ++j) {
      // Row i runs along the pad's x, from the finger's base (0) to its tip: tip up.
      const double kpa = has ? frame.tactile[pad.index][i * pad.cols + j] / 1000.0 : 0.0;
      const ImVec2 p0(x + j * c, y + (pad.rows - 1 - i) * c);
      draw->AddRectFilled(p0, p0 + ImVec2(c, c), has ? colourU32(magnitudeColour(kpa / scale_kpa)) : IM_COL32(210, 210, 210, 255));
    }
  draw->AddRect(ImVec2(x - 1, y - 1), ImVec2(x + pad.cols * c + 1, y + pad.rows * c + 1), kDrawingInk);
  return PixelRect{int(x), int(y), int(pad.cols * c), int(pad.rows * c)};
}

// One finger's pads at a frame, top to bottom from x, its name and summed pad force underneath;
// records each pad's rectangle in cells (by pad index). Returns the stack's width [px].
float drawFingerStack(ImDrawList* draw, const GuiFonts& fonts, const FingerStack& s, const RecordedFrame& frame,
                      float x, const TactileGrid& grid, double scale_kpa, std::vector<PixelRect>& cells) {
  const float c = grid.cell, sw = s.colsMax() * c;
  float y = grid.pads_y;
  double force = 0;
  for (const Pad& pad : s.pads) {
    cells[pad.index] = drawPad(draw, pad, frame, std::round(x + 0.5f * (sw - pad.cols * c)), y, c, scale_kpa);
    if (pad.index < int(frame.tactile_force.size())) force += frame.tactile_force[pad.index];
    y += pad.rows * c + kPadGap;
  }
  const ImU32 name_colour = s.finger >= 0 ? colourU32(fingerColour(s.finger)) : kDrawingInk;
  drawTextCentred(draw, fonts.small, ImVec2(x + 0.5f * sw, grid.foot_y), name_colour, s.label);
  drawTextCentred(draw, fonts.small, ImVec2(x + 0.5f * sw, grid.foot_y + fonts.small->FontSize + 2), kDrawingInk,
                  format("%.2f N", force));
  return sw;
}

}  // namespace

void drawTactilePanel(const GuiFonts& fonts, const PixelRect& rect, const TrialData& data,
                      const std::vector<ReportInstant>& instants, TrialReportLayout& layout) {
  beginPanel(fonts, "Tactile pads (fingertips up)", "tactile", rect);
  layout.tactile_instants.clear();
  layout.tactile_cells.clear();
  const Recording* rec = data.recording ? &*data.recording : nullptr;
  const std::vector<FingerStack> fingers = rec ? stacks(*rec->header) : std::vector<FingerStack>{};
  std::vector<const ReportInstant*> shown;
  for (const auto& i : instants)
    if (i.frame >= 0) shown.push_back(&i);
  if (!rec || fingers.empty() || shown.empty()) {
    drawNotAvailable(fonts, !rec ? data.recording_note
                                 : fingers.empty() ? "the recording has no tactile pads" : "no instant to show");
    endPanel();
    return;
  }
  const size_t npads = rec->header->value("tactile", json::array()).size();
  // One scale: the largest cell pressure shown, rounded up to a tick.
  const double max_pa = maxPressure(*rec, shown);
  const double scale_kpa = std::max(kMinScaleKPa, niceCeil(max_pa / 1000, 5));
  const ImVec2 at = ImGui::GetCursorScreenPos(), avail = ImGui::GetContentRegionAvail();
  const TactileGrid grid = tactileGrid(fonts, fingers, shown.size(), at, avail);

  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (size_t k = 0; k < shown.size(); ++k) {
    const RecordedFrame& frame = rec->frames[shown[k]->frame];
    layout.tactile_instants.push_back(shown[k]->label);
    layout.tactile_cells.emplace_back(npads);
    float x = grid.x_start + k * (grid.group_w + kInstantGap);
    drawTextCentred(draw, fonts.regular, ImVec2(x + 0.5f * grid.group_w, at.y), kDrawingInk,
                    format("%s  %.2f s", shown[k]->label.c_str(), frame.time));
    for (const auto& s : fingers)
      x += drawFingerStack(draw, fonts, s, frame, x, grid, scale_kpa, layout.tactile_cells.back()) + kFingerGap;
  }
  const float fs = fonts.small->FontSize, bar_x = at.x + avail.x - kBarWidth + 14;
  layout.colour_bar = drawColourBar(draw, fonts, ImVec2(bar_x, at.y), ImVec2(16, std::min(avail.y - fs - 6, 240.0f)),
                                    scale_kpa, "pressure [kPa]");
  const char* note = max_pa > 0 ? "one scale for all pads; N = pad forces per finger" : "no pad touched at these instants";
  draw->AddText(fonts.small, fs, ImVec2(at.x, at.y + avail.y - fs), kMutedInk, note);
  endPanel();
}

}  // namespace graspsim::report
