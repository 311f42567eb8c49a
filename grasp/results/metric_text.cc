#include "grasp/results/metric_text.h"

#include <cmath>
#include <sstream>

namespace graspsim {

std::string metricText(double value, int digits) {
  if (std::isnan(value)) return "–";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::ostringstream o;
  o.precision(digits);
  o << value;
  return o.str();
}

}  // namespace graspsim
