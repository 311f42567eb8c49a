#include "render/gui/colormap.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace graspsim::render::gui {

namespace {

// Piecewise-linear between stops chosen by eye along a viridis-like path (violet, blue, teal,
// green, yellow) with steadily rising lightness; nine stops keep the kinks invisible at the
// sizes we draw.
constexpr Rgb8 kMagnitudeStops[] = {{68, 1, 84},    {72, 40, 120},  {62, 74, 137}, {49, 104, 142}, {38, 130, 142},
                                    {31, 158, 137}, {53, 183, 121}, {110, 206, 88}, {253, 231, 37}};

Rgb8 alongStops(const Rgb8* stops, int count, double t) {
  const double x = std::clamp(t, 0.0, 1.0) * (count - 1);
  const int k = std::min(count - 2, static_cast<int>(std::floor(x)));
  return mix(stops[k], stops[k + 1], x - k);
}

}  // namespace

Rgb8 mix(const Rgb8& a, const Rgb8& b, double t) {
  const double s = std::clamp(t, 0.0, 1.0);
  auto channel = [s](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + (double(y) - double(x)) * s));
  };
  return {channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
}

Rgb8 magnitudeColour(double t) {
  if (std::isnan(t)) t = 0;
  return alongStops(kMagnitudeStops, static_cast<int>(std::size(kMagnitudeStops)), t);
}

Rgb8 rateColour(double t) {
  if (std::isnan(t)) return {200, 200, 200};
  // Muted tones: labels in black stay readable on every cell.
  constexpr Rgb8 stops[] = {{222, 92, 80}, {240, 190, 80}, {110, 190, 100}};
  return alongStops(stops, 3, t);
}

Rgb8 contrastingText(const Rgb8& c) {
  // Rec. 601 luma; the threshold leaves mid tones (amber, light green) with black text.
  const double luma = 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
  return luma < 110 ? Rgb8{255, 255, 255} : Rgb8{0, 0, 0};
}

}  // namespace graspsim::render::gui
