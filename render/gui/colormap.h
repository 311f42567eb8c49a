// Colour maps for reports: a perceptually ordered map for magnitudes (tactile pressure) and a
// red-amber-green map for rates (success). Plain C++, no GL or ImGui, so tests and other image
// writers (e.g. the viewer's heatmap PNGs) can use the same colours.
#pragma once

#include "render/image.h"

namespace graspsim::render::gui {

// Dark blue-violet (0) through teal and green to yellow (1), in the manner of matplotlib's
// viridis: lightness rises monotonically, so the map reads in grey print and for colour-blind
// readers. t is clamped to [0, 1]; NaN gives the t = 0 colour.
Rgb8 magnitudeColour(double t);

// Red (0) through amber (0.5) to green (1) for success rates and similar "good is high" fractions.
// t is clamped to [0, 1]; NaN gives a neutral grey (no data).
Rgb8 rateColour(double t);

// A colour mixed from a (t = 0) to b (t = 1), t clamped.
Rgb8 mix(const Rgb8& a, const Rgb8& b, double t);

// Black or white, whichever reads better on `background` (for labels on coloured cells).
Rgb8 contrastingText(const Rgb8& background);

}  // namespace graspsim::render::gui
