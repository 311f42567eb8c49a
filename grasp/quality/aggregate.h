// Quality over a set of trials (docs/quality.md): QF = √((1/K) Σ fᵢ⁻²), QT = √((1/K) Σ tᵢ⁻²) over
// the K successful grasps. Lower is better; a grasp with f = 0 (or t = 0) makes it +∞.
#pragma once

#include <vector>

namespace graspsim {

struct QualityAggregate {
  int k = 0;       // number of grasps aggregated
  double qf = 0;   // NaN when k = 0; +inf when some fᵢ = 0
  double qt = 0;   // same for tᵢ
};

// √((1/K) Σ vᵢ⁻²): NaN for no values, +inf if any vᵢ = 0. Throws std::invalid_argument for
// negative or non-finite values.
double inverseRms(const std::vector<double>& values);

// fs[i], ts[i] of the i-th successful grasp; sizes must match (std::invalid_argument otherwise).
QualityAggregate aggregateQuality(const std::vector<double>& fs, const std::vector<double>& ts);

}  // namespace graspsim
