// Drawing helpers for off-screen ImGui pictures (reports): fixed panels, "not available" notes,
// arrows, centred text and the colour bar. Includes ImGui: for .cc files and private headers only.
#pragma once

#include <string>

#include <imgui.h>

#include "render/gui/imgui_offscreen.h"
#include "render/gui/pixel_rect.h"
#include "render/image.h"

namespace graspsim::render::gui {

ImU32 colourU32(const Rgb8& c, int alpha = 255);
ImVec2 operator+(const ImVec2& a, const ImVec2& b);
ImVec2 operator-(const ImVec2& a, const ImVec2& b);
ImVec2 operator*(const ImVec2& a, float s);

// printf into a std::string (labels are short; longer output is cut at 511 characters).
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// A window at exactly `rect`, titled in bold, that cannot move, scroll or take focus. `id` keeps
// windows with equal titles apart. Always pair with endPanel().
void beginPanel(const GuiFonts& fonts, const std::string& title, const std::string& id, const PixelRect& rect);
void endPanel();

// "not available" and the reason, centred in what is left of the current panel.
void drawNotAvailable(const GuiFonts& fonts, const std::string& why);

// A line with a filled triangular head at `head`.
void drawArrow(ImDrawList* draw, ImVec2 tail, ImVec2 head, ImU32 colour, float thickness, float head_size);

// Text centred (horizontally, and vertically when centre_y) on `at`.
void drawTextCentred(ImDrawList* draw, ImFont* font, ImVec2 at, ImU32 colour, const std::string& text,
                     bool centre_y = false);

// A vertical magnitudeColour gradient from 0 (bottom) to `max_value` (top) with ticks on its
// right and `title` (with the unit) above it. Returns the gradient's rectangle.
PixelRect drawColourBar(ImDrawList* draw, const GuiFonts& fonts, ImVec2 top_left, ImVec2 size, double max_value,
                        const std::string& title);

}  // namespace graspsim::render::gui
