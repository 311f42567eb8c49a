#include "core/sensors/sensor_sampler.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/sensors/ray_cast.h"

namespace graspsim {

namespace {

// Simulated time is a running sum of dt: a reading due at k / R counts as due this much early,
// so rounding never pushes it one step late.
constexpr double kDueSlack = 1e-9;  // [s]

double dueTime(std::int64_t k, double rate) { return static_cast<double>(k) / rate; }

}  // namespace

bool isSampledSensor(SensorKind kind) {
  return kind == SensorKind::Scanner3D || kind == SensorKind::LineScanner || kind == SensorKind::Range1D ||
         kind == SensorKind::Switch;
}

std::vector<int> sampledSensors(const SceneModel& model) {
  std::vector<int> out;
  for (size_t s = 0; s < model.sensors.size(); ++s)
    if (isSampledSensor(model.sensors[s].kind)) out.push_back(static_cast<int>(s));
  return out;
}

double sensorRate(const Sensor& sensor) {
  return std::visit(
      [](const auto& p) -> double {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, Scanner3DParams> || std::is_same_v<P, LineScannerParams> ||
                      std::is_same_v<P, Range1DParams> || std::is_same_v<P, SwitchParams>)
          return p.rate;
        else
          return 0.0;
      },
      sensor.params);
}

SensorSampler::SensorSampler(const SceneModel& model) : model_(model) {
  for (int s : sampledSensors(model)) {
    due_.push_back({s, sensorRate(model.sensors[s]), 0});
    SensorSample none;
    none.time = -1;
    none.sensor = static_cast<int>(latest_.size());
    latest_.push_back(none);
  }
}

void SensorSampler::update(const SimState& state, const ContactList& contacts, double t) {
  if (due_.empty() || t < next_time_ - kDueSlack) return;
  next_time_ = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < due_.size(); ++i) {
    Due& d = due_[i];
    if (t >= dueTime(d.next, d.rate) - kDueSlack) {
      latest_[i] = read(state, contacts, i, t);
      pending_.push_back(latest_[i]);
      // Past every due time up to t: a step longer than the period reads once, not repeatedly.
      d.next = std::max(d.next + 1, static_cast<std::int64_t>(std::floor((t + kDueSlack) * d.rate)) + 1);
    }
    next_time_ = std::min(next_time_, dueTime(d.next, d.rate));
  }
}

std::vector<SensorSample> SensorSampler::take() {
  std::vector<SensorSample> out;
  out.swap(pending_);
  return out;
}

SensorSample SensorSampler::read(const SimState& state, const ContactList& contacts, size_t index, double t) const {
  const int sensor = due_[index].sensor;
  const Sensor& s = model_.sensors[sensor];
  SensorSample out;
  out.time = t;
  out.kind = s.kind;
  out.sensor = static_cast<int>(index);
  out.X_WS = state.X_WF[s.frame] * s.X_FS;
  switch (s.kind) {
    case SensorKind::Range1D: out.range = readRange1D(model_, state, sensor); break;
    case SensorKind::LineScanner: out.ranges = readLineScan(model_, state, sensor); break;
    case SensorKind::Scanner3D: {
      std::vector<Vec3> points;
      readScanner3D(model_, state, sensor, &points);
      out.points.reserve(points.size() * 3);
      for (const Vec3& p : points) out.points.insert(out.points.end(), {float(p.x()), float(p.y()), float(p.z())});
      break;
    }
    case SensorKind::Switch: out.on = readSwitch(model_, sensor, contacts); break;
    default: break;
  }
  return out;
}

}  // namespace graspsim
