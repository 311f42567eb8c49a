#include "render/gui/plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/gui/axis_ticks.h"
#include "render/gui/gui_widgets.h"

namespace graspsim::render::gui {

namespace {

constexpr ImU32 kInk = IM_COL32(40, 42, 46, 255);
constexpr ImU32 kGrid = IM_COL32(228, 230, 234, 255);
constexpr ImU32 kMarker = IM_COL32(150, 150, 160, 255);

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

// Widened to round tick values; a flat series gets a unit-wide band around it.
Range niceRange(Range r) {
  if (!r.valid()) return {0, 1};
  if (r.hi - r.lo < 1e-12) r.lo -= 0.5, r.hi += 0.5;
  // Headroom: curves should not run along the frame, and the instant labels sit at the top.
  r.hi += 0.12 * (r.hi - r.lo);
  const double step = niceStep(r.lo, r.hi, 5);
  return {std::floor(r.lo / step + 1e-9) * step, std::ceil(r.hi / step - 1e-9) * step};
}

// At most two points (min and max) per pixel column, in order: thousands of samples draw as fast
// as a few hundred and look the same.
std::vector<ImVec2> decimate(const std::vector<ImVec2>& points) {
  std::vector<ImVec2> out;
  size_t k = 0;
  while (k < points.size()) {
    const float column = std::floor(points[k].x);
    size_t lo = k, hi = k, end = k;
    while (end < points.size() && std::floor(points[end].x) == column) {
      if (points[end].y < points[lo].y) lo = end;
      if (points[end].y > points[hi].y) hi = end;
      ++end;
    }
    out.push_back(points[std::min(lo, hi)]);
    if (lo != hi) out.push_back(points[std::max(lo, hi)]);
    k = end;
  }
  return out;
}

}  // namespace

void drawPlot(const GuiFonts& fonts, ImVec2 pos, ImVec2 size, const PlotSpec& spec) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  ImFont* small = fonts.small;
  const float fs = small->FontSize;
  // Plot area: room for tick labels on the left, the y title on top, x ticks below.
  const ImVec2 p0(pos.x + 46, pos.y + fs + 6), p1(pos.x + size.x - spec.legend_width, pos.y + size.y - fs - 6);
  Range xr, yr;
  for (const auto& s : spec.series) {
    for (double x : s.x) xr.add(x);
    for (double y : s.y) yr.add(y);
  }
  if (!xr.valid()) xr = {0, 1};
  if (xr.hi - xr.lo < 1e-12) xr.hi = xr.lo + 1;
  yr = niceRange(yr);
  if (spec.y_min) yr.lo = *spec.y_min;
  if (spec.y_max) yr.hi = *spec.y_max;
  auto X = [&](double x) { return p0.x + float((x - xr.lo) / (xr.hi - xr.lo)) * (p1.x - p0.x); };
  auto Y = [&](double y) { return p1.y - float((y - yr.lo) / (yr.hi - yr.lo)) * (p1.y - p0.y); };

  draw->AddText(small, fs, ImVec2(pos.x + 4, pos.y), kInk, spec.title_y.c_str());
  // Grid and ticks.
  const double ys = niceStep(yr.lo, yr.hi, 5);
  for (double v : niceTicks(yr.lo, yr.hi, 5)) {
    const float y = Y(v);
    draw->AddLine(ImVec2(p0.x, y), ImVec2(p1.x, y), kGrid);
    const std::string t = tickLabel(v, ys);
    const float w = small->CalcTextSizeA(fs, FLT_MAX, 0, t.c_str()).x;
    draw->AddText(small, fs, ImVec2(p0.x - 6 - w, y - 0.5f * fs), kInk, t.c_str());
  }
  const double xs = niceStep(xr.lo, xr.hi, 8);
  for (double v : niceTicks(xr.lo, xr.hi, 8)) {
    const float x = X(v);
    draw->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), kGrid);
    draw->AddLine(ImVec2(x, p1.y), ImVec2(x, p1.y + 3), kInk);
    drawTextCentred(draw, small, ImVec2(x, p1.y + 4), kInk, tickLabel(v, xs));
  }
  draw->AddText(small, fs, ImVec2(p1.x + 8, p1.y + 4), kInk, spec.title_x.c_str());

  // Instants: dashed vertical lines, labels at the top of the plot area; a label that would run
  // into the previous one moves a line down, and one near the right end sits left of its line.
  float last_end = -1e9f;
  int level = 0;
  for (const auto& m : spec.markers) {
    if (m.x < xr.lo || m.x > xr.hi) continue;
    const float x = X(m.x);
    for (float y = p0.y; y < p1.y; y += 6) draw->AddLine(ImVec2(x, y), ImVec2(x, std::min(y + 3, p1.y)), kMarker);
    const float w = small->CalcTextSizeA(fs, FLT_MAX, 0, m.label.c_str()).x;
    const float lx = x + 3 + w > p1.x ? x - 3 - w : x + 3;
    level = lx < last_end + 4 ? level + 1 : 0;
    draw->AddText(small, fs, ImVec2(lx, p0.y + 1 + level * (fs + 1)), kMarker, m.label.c_str());
    last_end = std::max(last_end, lx + w);
  }

  draw->PushClipRect(p0, p1, true);
  for (const auto& s : spec.series) {
    std::vector<ImVec2> points;
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k)
      if (std::isfinite(s.x[k]) && std::isfinite(s.y[k])) points.emplace_back(X(s.x[k]), Y(s.y[k]));
    points = decimate(points);
    if (points.size() >= 2) draw->AddPolyline(points.data(), int(points.size()), s.colour, 0, s.thickness);
  }
  draw->PopClipRect();
  draw->AddRect(p0, p1, kInk);

  // Legend: a short line in the series' colour and its label.
  float ly = p0.y;
  for (const auto& s : spec.series) {
    const float lx = p1.x + 10;
    draw->AddLine(ImVec2(lx, ly + 0.5f * fs + 1), ImVec2(lx + 18, ly + 0.5f * fs + 1), s.colour, std::max(2.0f, s.thickness));
    draw->AddText(small, fs, ImVec2(lx + 24, ly), kInk, s.label.c_str());
    ly += fs + 3;
  }
}

}  // namespace graspsim::render::gui
