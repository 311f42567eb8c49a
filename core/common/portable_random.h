// Random draws that are the same bit for bit with every standard library: std::mt19937_64's raw
// output (fully specified by the standard) mapped to doubles and normals by our own transforms,
// never std::uniform_real_distribution or std::normal_distribution (whose algorithms the standard
// leaves to each library). Seeds that combine several numbers go through splitmix64. The uniform
// draws are exact everywhere; the normals use std::log, std::sqrt and std::cos, whose last bit
// the standard does not fix, so they are the same with the same maths library (glibc here).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "core/common/math.h"

namespace graspsim {

// splitmix64's finaliser: a well-mixed 64-bit value from any input (seed combination).
inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

struct PortableRng {
  std::mt19937_64 gen;
  explicit PortableRng(uint64_t seed) : gen(seed) {}
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(gen() >> 11) * 0x1.0p-53; }
  // Standard normal (Box-Muller, the cosine branch; 1 - u keeps the logarithm's argument > 0).
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * kPi * u2);
  }
};

}  // namespace graspsim
