#include "render/gui/gui_widgets.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "render/gui/axis_ticks.h"
#include "render/gui/colormap.h"

namespace graspsim::render::gui {

ImU32 colourU32(const Rgb8& c, int alpha) { return IM_COL32(c.r, c.g, c.b, alpha); }
ImVec2 operator+(const ImVec2& a, const ImVec2& b) { return ImVec2(a.x + b.x, a.y + b.y); }
ImVec2 operator-(const ImVec2& a, const ImVec2& b) { return ImVec2(a.x - b.x, a.y - b.y); }
ImVec2 operator*(const ImVec2& a, float s) { return ImVec2(a.x * s, a.y * s); }

std::string format(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

void beginPanel(const GuiFonts& fonts, const std::string& title, const std::string& id, const PixelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(float(rect.x), float(rect.y)), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(float(rect.w), float(rect.h)), ImGuiCond_Always);
  // Our own title bar: ImGui's takes the font current at Begin, and pushing a font across Begin
  // would unbalance the new window's texture stack.
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoScrollbar |
                                 ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                 ImGuiWindowFlags_NoNav;
  ImGui::Begin(("##" + id).c_str(), nullptr, flags);
  if (title.empty()) return;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 p0(float(rect.x), float(rect.y));
  const float h = fonts.bold->FontSize + 8;
  draw->PushClipRect(p0, p0 + ImVec2(float(rect.w), h), false);
  draw->AddRectFilled(p0 + ImVec2(1, 1), p0 + ImVec2(float(rect.w) - 1, h), ImGui::GetColorU32(ImGuiCol_TitleBg));
  draw->AddLine(p0 + ImVec2(1, h), p0 + ImVec2(float(rect.w) - 1, h), ImGui::GetColorU32(ImGuiCol_Border));
  draw->AddText(fonts.bold, fonts.bold->FontSize, p0 + ImVec2(8, 4), ImGui::GetColorU32(ImGuiCol_Text), title.c_str());
  draw->PopClipRect();
  const ImVec2 pad = ImGui::GetStyle().WindowPadding;
  ImGui::SetCursorScreenPos(p0 + ImVec2(pad.x, h + pad.y));
}

void endPanel() { ImGui::End(); }

void drawNotAvailable(const GuiFonts& fonts, const std::string& why) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 centre = at + avail * 0.5f;
  draw->AddRectFilled(at, at + avail, IM_COL32(246, 246, 248, 255));
  drawTextCentred(draw, fonts.bold, centre - ImVec2(0, 10), IM_COL32(120, 124, 130, 255), "not available", true);
  // Long reasons (file errors) are wrapped at the panel width.
  const float wrap = avail.x - 20;
  const ImVec2 size = fonts.small->CalcTextSizeA(fonts.small->FontSize, FLT_MAX, wrap, why.c_str());
  draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(centre.x - 0.5f * size.x, centre.y + 4),
                IM_COL32(120, 124, 130, 255), why.c_str(), nullptr, wrap);
}

void drawArrow(ImDrawList* draw, ImVec2 tail, ImVec2 head, ImU32 colour, float thickness, float head_size) {
  const ImVec2 d = head - tail;
  const float length = std::sqrt(d.x * d.x + d.y * d.y);
  if (length < 1e-3f) return;
  const ImVec2 u = d * (1.0f / length), n(-u.y, u.x);
  const float h = std::min(head_size, 0.6f * length);
  const ImVec2 base = head - u * h;
  draw->AddLine(tail, base, colour, thickness);
  draw->AddTriangleFilled(head, base + n * (0.5f * h), base - n * (0.5f * h), colour);
}

void drawTextCentred(ImDrawList* draw, ImFont* font, ImVec2 at, ImU32 colour, const std::string& text, bool centre_y) {
  const ImVec2 size = font->CalcTextSizeA(font->FontSize, FLT_MAX, 0, text.c_str());
  draw->AddText(font, font->FontSize, ImVec2(std::round(at.x - 0.5f * size.x), std::round(centre_y ? at.y - 0.5f * size.y : at.y)),
                colour, text.c_str());
}

PixelRect drawColourBar(ImDrawList* draw, const GuiFonts& fonts, ImVec2 top_left, ImVec2 size, double max_value,
                        const std::string& title) {
  const ImU32 ink = IM_COL32(40, 42, 46, 255);
  draw->AddText(fonts.small, fonts.small->FontSize, top_left, ink, title.c_str());
  const float y0 = top_left.y + fonts.small->FontSize + 8, y1 = top_left.y + size.y;
  const float x0 = top_left.x, x1 = top_left.x + size.x;
  // One band per pixel row: smooth at any height.
  for (float y = y0; y < y1; y += 1) {
    const double t = 1.0 - (y - y0 + 0.5) / (y1 - y0);
    draw->AddRectFilled(ImVec2(x0, y), ImVec2(x1, y + 1), colourU32(magnitudeColour(t)));
  }
  draw->AddRect(ImVec2(x0 - 1, y0 - 1), ImVec2(x1 + 1, y1 + 1), ink);
  const double step = niceStep(0, max_value, 5);
  for (double v : niceTicks(0, max_value, 5)) {
    const float y = y1 - float(v / max_value) * (y1 - y0);
    draw->AddLine(ImVec2(x1, y), ImVec2(x1 + 4, y), ink);
    draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(x1 + 6, y - 0.5f * fonts.small->FontSize), ink,
                  tickLabel(v, step).c_str());
  }
  return PixelRect{int(x0), int(y0), int(x1 - x0), int(y1 - y0)};
}

}  // namespace graspsim::render::gui
