#include "core/sensors/tactile_noise.h"

#include <algorithm>
#include <cmath>

namespace graspsim {

TactileNoise::TactileNoise(const TactileParams& p, uint64_t seed, int sensor)
    : p_(p), stream_seed_(splitmix64(splitmix64(seed) ^ static_cast<uint64_t>(sensor))),
      ideal_(p.noise == 0 && p.offset == 0 && p.dead_fraction == 0 && p.bits == 0 && p.threshold == 0),
      rng_(stream_seed_) {
  reset();
}

void TactileNoise::reset() {
  rng_ = PortableRng(stream_seed_);
  const size_t n = static_cast<size_t>(p_.rows) * p_.cols;
  offset_.assign(n, 0.0);
  dead_.assign(n, 0);
  // Fixed per-cell parts first, in cell order, so they do not depend on how many frames follow.
  if (p_.offset > 0)
    for (double& o : offset_) o = p_.offset * rng_.normal();
  if (p_.dead_fraction > 0)
    for (char& d : dead_) d = rng_.uniform() < p_.dead_fraction;
}

double TactileNoise::quantised(double p) const {
  if (p_.bits <= 0) return p;
  const double step = p_.max_pressure / (std::ldexp(1.0, p_.bits) - 1);
  return std::round(p / step) * step;
}

void TactileNoise::read(const std::vector<double>& ideal, std::vector<double>& out) {
  out.resize(ideal.size());
  if (ideal_) {
    std::copy(ideal.begin(), ideal.end(), out.begin());
    return;
  }
  for (size_t k = 0; k < ideal.size(); ++k) {
    double p = ideal[k] + offset_[k];
    if (p_.noise > 0) p += p_.noise * rng_.normal();  // drawn for dead cells too: one draw per cell and frame
    p = quantised(std::clamp(p, 0.0, p_.max_pressure));
    out[k] = dead_[k] || p < p_.threshold ? 0.0 : p;
  }
}

}  // namespace graspsim
