// Numbers of results as text for tables (summary.md, search.md, the gallery): `digits`
// significant digits, "–" for a missing value (NaN), "inf" for an infinite QF or QT.
#pragma once

#include <string>

namespace graspsim {

std::string metricText(double value, int digits = 3);

}  // namespace graspsim
