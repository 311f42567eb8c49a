// Samples a scene's range and switch sensors (3D scanner, line scanner, 1D range, switch) at their
// own rates while a simulation steps: what `graspsim sim`, trials and live runs record
// (docs/recording-format.md, "Sensor samples"). Cameras are rendered, tactile pads are updated
// every step (TactileSystem); neither is sampled here.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/physics/contact.h"
#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim {

// One reading of one sensor. Which payload field is filled depends on the sensor's kind.
struct SensorSample {
  double time = 0;               // [s] simulated time of the reading
  SensorKind kind = SensorKind::Range1D;
  int sensor = -1;               // position in sampledSensors(model): the recording header's "sensors" order
  Pose X_WS = Pose::Identity();  // the sensor frame in the world when read
  double range = std::numeric_limits<double>::quiet_NaN();  // range1d [m], NaN: nothing within range
  std::vector<double> ranges;    // line_scanner: per ray [m], NaN: no hit
  std::vector<float> points;     // scanner3d: the hits in the world (n x 3) [m]
  bool on = false;               // switch
};

// Whether a sensor of this kind is sampled by SensorSampler.
bool isSampledSensor(SensorKind kind);
// The model's sampled sensors in model order (the recording header's "sensors" order).
std::vector<int> sampledSensors(const SceneModel& model);
// The rate [Hz] a sampled sensor is read at (its scene `rate`).
double sensorRate(const Sensor& sensor);

class SensorSampler {
 public:
  explicit SensorSampler(const SceneModel& model);

  bool empty() const { return due_.empty(); }
  // Reads every sensor that is due at time t [s]: a sensor of rate R is read at the first update
  // at or after each k / R (k = 0, 1, ...), once. Cheap (one comparison) when none is due; calling
  // it twice at the same time reads nothing new.
  void update(const SimState& state, const ContactList& contacts, double t);
  // The samples read since the last take(), in reading order.
  std::vector<SensorSample> take();
  // Every sensor's newest sample so far, by position in sampledSensors() (time < 0: none yet).
  const std::vector<SensorSample>& latest() const { return latest_; }

 private:
  struct Due {
    int sensor;
    double rate;         // [Hz]
    std::int64_t next;   // index k of the next reading, due at k / rate
  };
  SensorSample read(const SimState& state, const ContactList& contacts, size_t index, double t) const;

  const SceneModel& model_;
  std::vector<Due> due_;
  double next_time_ = 0;  // [s] earliest next reading over all sensors
  std::vector<SensorSample> pending_, latest_;
};

}  // namespace graspsim
