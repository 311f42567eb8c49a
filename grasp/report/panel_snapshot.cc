// One 3D snapshot panel: the rendered picture, the contact forces on the object as arrows drawn
// over it (never hidden by a finger), and a caption with the time and the arrow scale.
#include <cmath>

#include "grasp/report/trial_panels.h"
#include "render/gui/gui_widgets.h"

namespace graspsim::report {

using namespace render::gui;

namespace {

// The sensors' marks under the force arrows: rays cyan (grey: nothing within range), scan points
// blue, switches green while on and grey while off, ringed so they show on any link colour.
void drawSensorMarks(ImDrawList* draw, const ImVec2& p0, const SensorMarks& marks) {
  auto at = [&](const Eigen::Vector2d& px) { return p0 + ImVec2(float(px.x() + 0.5), float(px.y() + 0.5)); };
  for (const Eigen::Vector2d& p : marks.points) draw->AddRectFilled(at(p) - ImVec2(1, 1), at(p) + ImVec2(1, 1), IM_COL32(31, 119, 180, 200));
  for (const auto& r : marks.rays)
    draw->AddLine(at(r.from_px), at(r.to_px), r.hit ? IM_COL32(23, 190, 207, 230) : IM_COL32(150, 150, 150, 200), 1.5f);
  for (const auto& s : marks.switches) {
    draw->AddCircleFilled(at(s.at_px), 5.0f, s.on ? IM_COL32(44, 160, 44, 255) : IM_COL32(140, 140, 140, 255));
    draw->AddCircle(at(s.at_px), 5.0f, kDrawingInk, 0, 1.5f);
  }
}

}  // namespace

void drawSnapshotPanel(const GuiFonts& fonts, const PixelRect& rect, const std::string& title, const Snapshot* shot,
                       ImTextureID image, double newtons_per_metre, const std::string& note) {
  beginPanel(fonts, title, "snapshot " + title, rect);
  if (!shot || !image) {
    drawNotAvailable(fonts, note);
    endPanel();
    return;
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 at = ImGui::GetCursorScreenPos(), avail = ImGui::GetContentRegionAvail();
  const ImVec2 p0(std::round(at.x + 0.5f * (avail.x - shot->image.width)), at.y);
  const ImVec2 p1 = p0 + ImVec2(float(shot->image.width), float(shot->image.height));
  draw->AddImage(image, p0, p1);
  draw->PushClipRect(p0, p1, true);
  drawSensorMarks(draw, p0, shot->sensors);
  if (!shot->sensors.empty()) {  // the legend in the picture's corner: the caption line is full
    const char* legend = "sensors: cyan rays, blue scan points, switch green = on, grey = off";
    const ImVec2 size = fonts.small->CalcTextSizeA(fonts.small->FontSize, 1e9f, 0, legend);
    draw->AddRectFilled(p0 + ImVec2(3, 3), p0 + ImVec2(9, 7) + size, IM_COL32(255, 255, 255, 210));
    draw->AddText(fonts.small, fonts.small->FontSize, p0 + ImVec2(6, 5), kTextInk, legend);
  }
  for (const auto& a : shot->forces) {
    // Pixel centres are at +0.5 in picture units (render/camera.h).
    const ImVec2 tail = p0 + ImVec2(float(a.tail_px.x() + 0.5), float(a.tail_px.y() + 0.5));
    const ImVec2 head = p0 + ImVec2(float(a.head_px.x() + 0.5), float(a.head_px.y() + 0.5));
    drawArrow(draw, tail, head, IM_COL32(220, 30, 30, 235), 2.0f, 8.0f);
    draw->AddCircleFilled(head, 2.5f, IM_COL32(255, 230, 0, 255));
  }
  draw->PopClipRect();
  std::string caption = format("t = %.3f s", shot->time);
  if (!shot->forces.empty() && newtons_per_metre > 0)
    caption += format("   red: contact forces on the object, 1 cm = %.2g N", newtons_per_metre * 0.01);
  else
    caption += "   no hand-object contact";
  draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(at.x, p1.y + 3), kMutedInk, caption.c_str());
  endPanel();
}

}  // namespace graspsim::report
