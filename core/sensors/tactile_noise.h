// What a real tactile pad's electronics do to the ideal cell pressures before anyone reads them:
// a fixed offset per cell and dead cells (drawn once per run), additive Gaussian noise per frame,
// clamping to the measurable range [0, max_pressure], quantisation to the converter's steps and a
// noise floor below which a cell reads 0. Draws come from a PortableRng seeded with the run's seed
// and the sensor's index, so the same run reads the same noise bit for bit (with the same maths
// library: portable_random.h).
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/portable_random.h"
#include "core/scene/sensor_params.h"

namespace graspsim {

class TactileNoise {
 public:
  TactileNoise(const TactileParams& p, uint64_t seed, int sensor);
  // True when the readings are the ideal pressures (every imperfection off): read() is then a copy.
  bool ideal() const { return ideal_; }
  // Restarts the random stream and redraws the fixed offsets and dead cells (same as at construction).
  void reset();
  // One frame's readings [Pa] from the ideal pressures [Pa] (same size).
  void read(const std::vector<double>& ideal, std::vector<double>& out);

 private:
  double quantised(double p) const;

  TactileParams p_;
  uint64_t stream_seed_;
  bool ideal_;
  PortableRng rng_;
  std::vector<double> offset_;  // per cell [Pa]
  std::vector<char> dead_;      // per cell
};

}  // namespace graspsim
