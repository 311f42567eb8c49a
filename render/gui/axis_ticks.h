// Round numbers for plot axes and colour bars (1, 2, 2.5 or 5 times a power of ten), and their
// labels. Plain C++.
#pragma once

#include <string>
#include <vector>

namespace graspsim::render::gui {

// The smallest "nice" step (1, 2, 2.5, 5 x 10^k) that splits [lo, hi] into at most max_ticks
// intervals.
double niceStep(double lo, double hi, int max_ticks);

// Multiples of niceStep inside [lo, hi] (both ends included when they are multiples).
std::vector<double> niceTicks(double lo, double hi, int max_ticks);

// The smallest multiple of niceStep(0, x, ticks) that is >= x (x > 0), for axis and colour-bar ends.
double niceCeil(double x, int max_ticks);

// A tick label with as many decimals as `step` needs ("0.25", "40", "-1.5"); never "-0".
std::string tickLabel(double value, double step);

}  // namespace graspsim::render::gui
