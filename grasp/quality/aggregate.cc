#include "grasp/quality/aggregate.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace graspsim {

double inverseRms(const std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (double v : values) {
    if (!(v >= 0) || !std::isfinite(v)) throw std::invalid_argument("inverseRms: values must be finite and >= 0");
    if (v == 0) return std::numeric_limits<double>::infinity();
    sum += 1 / (v * v);
  }
  return std::sqrt(sum / static_cast<double>(values.size()));
}

QualityAggregate aggregateQuality(const std::vector<double>& fs, const std::vector<double>& ts) {
  if (fs.size() != ts.size()) throw std::invalid_argument("aggregateQuality: f and t lists differ in length");
  QualityAggregate a;
  a.k = static_cast<int>(fs.size());
  a.qf = inverseRms(fs);
  a.qt = inverseRms(ts);
  return a;
}

}  // namespace graspsim
