#include "render/gui/axis_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace graspsim::render::gui {

double niceStep(double lo, double hi, int max_ticks) {
  const double span = std::abs(hi - lo);
  if (!(span > 0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(1, max_ticks);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= raw * (1 - 1e-9)) return m * p;
  return 10 * p;
}

std::vector<double> niceTicks(double lo, double hi, int max_ticks) {
  if (hi < lo) std::swap(lo, hi);
  const double step = niceStep(lo, hi, max_ticks);
  std::vector<double> ticks;
  // Tolerance: a tick a rounding error outside [lo, hi] (e.g. 0.30000000000000004) still counts.
  const double eps = 1e-9 * step;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps && ticks.size() < 1000; k += 1)
    ticks.push_back(k * step);
  return ticks;
}

double niceCeil(double x, int max_ticks) {
  if (!(x > 0)) return 1.0;
  const double step = niceStep(0, x, max_ticks);
  return std::ceil(x / step - 1e-9) * step;
}

std::string tickLabel(double value, double step) {
  int decimals = 0;
  // Enough decimals that neighbouring ticks differ (2.5 x 10^-k needs one more).
  while (decimals < 6 && std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) > 1e-6)
    ++decimals;
  if (std::abs(value) < 0.5 * step * 1e-6) value = 0;  // no "-0"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

}  // namespace graspsim::render::gui
