// The planning panels: the camera image with the extracted contour, and the top view of the
// bounding volume with the chosen approach and the best rejected candidates (plan.json).
#include <algorithm>
#include <cmath>

#include "grasp/report/trial_panels.h"
#include "render/gui/axis_ticks.h"
#include "render/gui/gui_widgets.h"

namespace graspsim::report {

using namespace render::gui;
using render::Rgb8;
using json = nlohmann::json;

const char* const kFingerNames[3] = {"f1", "f2", "thumb"};

Rgb8 fingerColour(int finger) {
  static const Rgb8 colours[] = {{31, 119, 180}, {230, 120, 20}, {44, 160, 44}};
  return finger >= 0 && finger < 3 ? colours[finger] : Rgb8{120, 120, 120};
}

int fingerOf(const std::string& name) {
  if (name.find("thumb") != std::string::npos) return 2;
  if (name.find("f1") != std::string::npos) return 0;
  if (name.find("f2") != std::string::npos) return 1;
  return -1;
}

namespace {

const json& planPart(const TrialData& d, const char* key) {
  static const json none;
  return d.plan.is_object() && d.plan.contains(key) ? d.plan[key] : none;
}

// Maps table-frame metres to screen pixels with equal scales, x right and y up.
struct TopMap {
  double cx = 0, cy = 0, scale = 1;  // [px/m]
  ImVec2 centre;
  ImVec2 operator()(double x, double y) const {
    return ImVec2(centre.x + float((x - cx) * scale), centre.y - float((y - cy) * scale));
  }
};

// ImGui fills convex polygons only; concave contours (a banana) get just their outline.
bool isConvex(const std::vector<ImVec2>& poly) {
  int sign = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const ImVec2 a = poly[i], b = poly[(i + 1) % poly.size()], c = poly[(i + 2) % poly.size()];
    const float cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    if (std::abs(cross) < 1e-6f) continue;
    const int s = cross > 0 ? 1 : -1;
    if (sign && s != sign) return false;
    sign = s;
  }
  return true;
}

void addPoints(const json& fingers, std::vector<std::pair<double, double>>& pts, bool open_points) {
  if (!fingers.is_array()) return;
  for (const auto& f : fingers) {
    if (auto p = jsonPoint(f.value("touch_point", json()))) pts.push_back(*p);
    if (open_points)
      if (auto p = jsonPoint(f.value("open_point", json()))) pts.push_back(*p);
  }
}

void drawFingers(ImDrawList* draw, const TopMap& map, const json& fingers, bool chosen) {
  if (!fingers.is_array()) return;
  for (size_t i = 0; i < fingers.size(); ++i) {
    const json& f = fingers[i];
    const auto open = jsonPoint(f.value("open_point", json())), touch = jsonPoint(f.value("touch_point", json()));
    const auto normal = jsonPoint(f.value("normal", json()));
    const ImU32 c = chosen ? colourU32(fingerColour(int(i))) : IM_COL32(150, 150, 158, 150);
    if (open && touch) {
      const ImVec2 a = map(open->first, open->second), b = map(touch->first, touch->second);
      if (chosen) {
        drawArrow(draw, a, b, c, 2.0f, 9.0f);  // the closing path, towards the touch point
        draw->AddCircle(a, 5, c, 16, 2.0f);     // open point
      } else {
        draw->AddLine(a, b, c, 1.0f);
      }
    }
    if (touch) {
      const ImVec2 b = map(touch->first, touch->second);
      draw->AddCircleFilled(b, chosen ? 5.0f : 3.0f, chosen ? kDrawingInk : c, 16);
      if (chosen && normal) {
        // Outward surface normal, 20 px long whatever the zoom.
        const double n = std::hypot(normal->first, normal->second);
        if (n > 0) {
          const ImVec2 tip = b + ImVec2(float(normal->first / n), -float(normal->second / n)) * 22.0f;
          drawArrow(draw, b, tip, IM_COL32(200, 40, 40, 255), 1.5f, 7.0f);
        }
      }
    }
  }
}

// The contour and the chosen fingers' paths fill the area (rejected candidates may lie outside).
TopMap fitTopMap(const std::vector<std::pair<double, double>>& contour, const json& chosen, ImVec2 area0,
                 ImVec2 area1) {
  std::vector<std::pair<double, double>> pts = contour;
  if (chosen.is_object()) addPoints(chosen.value("fingers", json()), pts, true);
  if (pts.empty()) pts.push_back({0, 0});
  double x0 = pts[0].first, x1 = x0, y0 = pts[0].second, y1 = y0;
  for (const auto& [x, y] : pts) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  TopMap map;
  map.cx = 0.5 * (x0 + x1);
  map.cy = 0.5 * (y0 + y1);
  map.scale = 0.88 * std::min((area1.x - area0.x) / std::max(0.02, x1 - x0), (area1.y - area0.y) / std::max(0.02, y1 - y0));
  map.centre = (area0 + area1) * 0.5f;
  return map;
}

// A light grid every niceStep, in metres of the table frame.
void drawTableGrid(ImDrawList* draw, const TopMap& map, ImVec2 area0, ImVec2 area1) {
  const double half_w = 0.5 * (area1.x - area0.x) / map.scale, half_h = 0.5 * (area1.y - area0.y) / map.scale;
  const double grid = niceStep(0, 2 * half_w, 8);
  for (double gx : niceTicks(map.cx - half_w, map.cx + half_w, int(2 * half_w / grid)))
    draw->AddLine(ImVec2(map(gx, 0).x, area0.y), ImVec2(map(gx, 0).x, area1.y), IM_COL32(232, 234, 238, 255));
  for (double gy : niceTicks(map.cy - half_h, map.cy + half_h, int(2 * half_h / grid)))
    draw->AddLine(ImVec2(area0.x, map(0, gy).y), ImVec2(area1.x, map(0, gy).y), IM_COL32(232, 234, 238, 255));
}

void drawContour(ImDrawList* draw, const TopMap& map, const std::vector<std::pair<double, double>>& contour) {
  if (contour.size() < 3) return;
  std::vector<ImVec2> poly;
  for (const auto& [x, y] : contour) poly.push_back(map(x, y));
  if (isConvex(poly)) draw->AddConvexPolyFilled(poly.data(), int(poly.size()), IM_COL32(170, 200, 235, 110));
  draw->AddPolyline(poly.data(), int(poly.size()), IM_COL32(40, 90, 160, 255), ImDrawFlags_Closed, 2.0f);
}

// Up to three rejected candidates in grey (drawn under the chosen one); one legend line each.
std::vector<std::string> drawRejected(ImDrawList* draw, const TopMap& map, const json& rejected) {
  std::vector<std::string> lines;
  if (!rejected.is_array()) return lines;
  for (size_t k = 0; k < rejected.size() && k < 3; ++k) {
    drawFingers(draw, map, rejected[k].value("fingers", json()), false);
    std::string line = format("#%zu %s", k + 1, withSpaces(rejected[k].value("status", std::string("?"))).c_str());
    if (auto f = jsonNumber(rejected[k], "f2d")) line += format(" (f2D %.3g)", *f);
    const std::string detail = rejected[k].value("detail", std::string());
    if (!detail.empty()) line += ": " + detail;
    lines.push_back(line);
  }
  return lines;
}

// The chosen approach's fingers and a cross at the hand centre.
void drawChosen(ImDrawList* draw, const TopMap& map, const json& chosen) {
  if (!chosen.is_object()) return;
  drawFingers(draw, map, chosen.value("fingers", json()), true);
  const auto x = jsonNumber(chosen, "x"), y = jsonNumber(chosen, "y");
  if (!x || !y) return;
  const ImVec2 c = map(*x, *y);
  draw->AddLine(c - ImVec2(7, 0), c + ImVec2(7, 0), kDrawingInk, 1.5f);
  draw->AddLine(c - ImVec2(0, 7), c + ImVec2(0, 7), kDrawingInk, 1.5f);
}

// A round-length scale bar at the bottom left, the x and y axes at the bottom right.
void drawScaleAndAxes(ImDrawList* draw, const GuiFonts& fonts, const TopMap& map, ImVec2 area0, ImVec2 area1) {
  const double bar = niceStep(0, 0.25 * (area1.x - area0.x) / map.scale, 1);
  const ImVec2 s0 = area0 + ImVec2(14, area1.y - area0.y - 16), s1 = s0 + ImVec2(float(bar * map.scale), 0);
  draw->AddLine(s0, s1, kDrawingInk, 2.0f);
  draw->AddLine(s0 - ImVec2(0, 4), s0 + ImVec2(0, 4), kDrawingInk, 1.5f);
  draw->AddLine(s1 - ImVec2(0, 4), s1 + ImVec2(0, 4), kDrawingInk, 1.5f);
  const std::string bar_label = bar >= 0.01 ? format("%g cm", bar * 100) : format("%g mm", bar * 1000);
  const ImVec2 label_at = (s0 + s1) * 0.5f - ImVec2(0, fonts.small->FontSize + 4);
  const float lw = fonts.small->CalcTextSizeA(fonts.small->FontSize, FLT_MAX, 0, bar_label.c_str()).x;
  draw->AddRectFilled(label_at - ImVec2(0.5f * lw + 3, 0), label_at + ImVec2(0.5f * lw + 3, fonts.small->FontSize),
                      IM_COL32(250, 250, 252, 220));
  drawTextCentred(draw, fonts.small, label_at, kDrawingInk, bar_label);
  const ImVec2 o = area1 - ImVec2(50, 14);
  drawArrow(draw, o, o + ImVec2(30, 0), kDrawingInk, 1.5f, 7);
  drawArrow(draw, o, o - ImVec2(0, 30), kDrawingInk, 1.5f, 7);
  draw->AddText(fonts.small, fonts.small->FontSize, o + ImVec2(32, -8), kDrawingInk, "x");
  draw->AddText(fonts.small, fonts.small->FontSize, o + ImVec2(4, -40), kDrawingInk, "y");
}

// Three lines under the drawing from `at`: what the marks are, the finger colours and the chosen
// approach, the rejected candidates.
void drawTopViewLegend(ImDrawList* draw, const GuiFonts& fonts, ImVec2 at, float width, const json& volume,
                       const json& chosen, const std::vector<std::string>& rejected_lines) {
  const float fs = fonts.small->FontSize;
  float ly = at.y;
  std::string first = "blue: bounding volume contour";
  if (auto z = jsonNumber(volume, "zmax")) first += format(" (zmax %.1f cm)", *z * 100);
  first += fonts.label(";  ○ open point → touch ●, red: surface normal", ";  o open point -> touch *, red: surface normal");
  draw->AddText(fonts.small, fs, ImVec2(at.x, ly), kMutedInk, first.c_str());
  ly += fs + 2;
  float lx = at.x;
  for (int f = 0; f < 3; ++f) {
    draw->AddRectFilled(ImVec2(lx, ly + 3), ImVec2(lx + 10, ly + fs - 1), colourU32(fingerColour(f)));
    draw->AddText(fonts.small, fs, ImVec2(lx + 14, ly), kDrawingInk, kFingerNames[f]);
    lx += 60;
  }
  std::string chosen_text = chosen.is_object() ? "chosen approach" : "no chosen approach";
  if (auto f = jsonNumber(chosen, "f2d")) chosen_text += format(", f2D %.3g", *f);
  chosen_text += ";  + hand centre";
  draw->AddText(fonts.small, fs, ImVec2(lx + 10, ly), kDrawingInk, chosen_text.c_str());
  ly += fs + 2;
  std::string rej = rejected_lines.empty() ? "best rejected: none recorded" : "grey, best rejected: ";
  for (size_t k = 0; k < rejected_lines.size(); ++k) rej += (k ? ";  " : "") + rejected_lines[k];
  draw->PushClipRect(ImVec2(at.x, ly), ImVec2(at.x + width, ly + fs + 2), true);
  draw->AddText(fonts.small, fs, ImVec2(at.x, ly), kMutedInk, rej.c_str());
  draw->PopClipRect();
}

}  // namespace

void drawCameraPanel(const GuiFonts& fonts, const PixelRect& rect, const TrialData& data, ImTextureID camera) {
  beginPanel(fonts, "Overhead camera and extracted contour", "camera", rect);
  const json& blob = planPart(data, "blob");
  const bool has_outline = blob.is_object() && blob.contains("outline_px") && blob["outline_px"].is_array();
  if (data.camera.empty() && !has_outline) {
    drawNotAvailable(fonts, data.camera_note + (data.plan_note.empty() ? "" : "; " + data.plan_note));
    endPanel();
    return;
  }
  const int iw = data.camera.empty() ? 640 : data.camera.width, ih = data.camera.empty() ? 480 : data.camera.height;
  const ImVec2 at = ImGui::GetCursorScreenPos(), avail = ImGui::GetContentRegionAvail();
  const float caption = fonts.small->FontSize + 6;
  const float s = std::min(avail.x / iw, (avail.y - caption) / ih);
  const ImVec2 p0(std::round(at.x + 0.5f * (avail.x - s * iw)), at.y), p1 = p0 + ImVec2(s * iw, s * ih);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  if (camera) draw->AddImage(camera, p0, p1);
  else draw->AddRectFilled(p0, p1, IM_COL32(60, 60, 60, 255));
  if (has_outline) {
    // Pixel (u, v) is centred at (u + 0.5, v + 0.5) in picture units (render/camera.h).
    std::vector<ImVec2> pts;
    for (const auto& q : blob["outline_px"])
      if (auto p = jsonPoint(q)) pts.push_back(p0 + ImVec2(float(p->first + 0.5) * s, float(p->second + 0.5) * s));
    if (pts.size() >= 2) draw->AddPolyline(pts.data(), int(pts.size()), IM_COL32(40, 255, 60, 255), ImDrawFlags_Closed, 2.0f);
  }
  std::string text = format("%d x %d px", iw, ih);
  if (data.camera.empty()) text += " (camera.png not available)";
  if (auto a = jsonNumber(blob, "area_px")) text += format("   blob %.0f px", *a);
  if (auto a = jsonNumber(blob, "contour_area_m2")) text += format("   contour %.1f cm²", *a * 1e4);
  if (has_outline) text += "   green: extracted outline";
  else text += "   (no outline in plan.json)";
  draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(at.x, p1.y + 4), kMutedInk, text.c_str());
  endPanel();
}

void drawTopViewPanel(const GuiFonts& fonts, const PixelRect& rect, const TrialData& data) {
  beginPanel(fonts, "Top view: bounding volume and approach", "topview", rect);
  const json& volume = planPart(data, "bounding_volume");
  const json& chosen = planPart(data, "chosen");
  std::vector<std::pair<double, double>> contour;
  if (volume.is_object() && volume.contains("contour") && volume["contour"].is_array())
    for (const auto& q : volume["contour"])
      if (auto p = jsonPoint(q)) contour.push_back(*p);
  if (contour.empty() && !chosen.is_object()) {
    drawNotAvailable(fonts, data.plan.is_object() ? "plan.json has no bounding volume or chosen approach"
                                                  : data.plan_note);
    endPanel();
    return;
  }
  const ImVec2 at = ImGui::GetCursorScreenPos(), avail = ImGui::GetContentRegionAvail();
  const float legend_h = 3 * (fonts.small->FontSize + 2) + 6;
  const ImVec2 area0 = at, area1 = at + ImVec2(avail.x, avail.y - legend_h);
  const TopMap map = fitTopMap(contour, chosen, area0, area1);

  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect(area0, area1, true);
  draw->AddRectFilled(area0, area1, IM_COL32(250, 250, 252, 255));
  drawTableGrid(draw, map, area0, area1);
  drawContour(draw, map, contour);
  const std::vector<std::string> rejected_lines = drawRejected(draw, map, planPart(data, "best_rejected"));
  drawChosen(draw, map, chosen);
  drawScaleAndAxes(draw, fonts, map, area0, area1);
  draw->PopClipRect();
  draw->AddRect(area0, area1, IM_COL32(200, 203, 208, 255));
  drawTopViewLegend(draw, fonts, ImVec2(at.x, area1.y + 4), avail.x, volume, chosen, rejected_lines);
  endPanel();
}

}  // namespace graspsim::report
