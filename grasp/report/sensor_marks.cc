#include "grasp/report/sensor_marks.h"

#include <algorithm>
#include <cmath>

namespace graspsim::report {

namespace {

// A world point in the picture, or false when it is behind the camera.
bool toPixels(const render::CameraView& view, const Vec3& p_W, Eigen::Vector2d& px) {
  const render::PixelPoint p = render::project(view, p_W);
  px = Eigen::Vector2d(p.u, p.v);
  return p.depth > 0;
}

void addRay(const render::CameraView& view, const Pose& X_WS, const Vec3& dir_S, double length, bool hit, SensorMarks& out) {
  SensorMarks::Ray r;
  r.hit = hit;
  if (toPixels(view, X_WS.translation(), r.from_px) && toPixels(view, X_WS * (length * dir_S), r.to_px)) out.rays.push_back(r);
}

void addSample(const render::CameraView& view, const RecordedSensor& sensor, const SensorSample& s, SensorMarks& out) {
  switch (sensor.kind) {
    case SensorKind::Range1D: {
      const bool hit = std::isfinite(s.range);
      addRay(view, s.X_WS, Vec3::UnitZ(), hit ? s.range : sensor.max_range, hit, out);
      break;
    }
    case SensorKind::LineScanner:
      for (size_t i = 0; i < s.ranges.size(); ++i) {
        if (!std::isfinite(s.ranges[i])) continue;
        const double a = s.ranges.size() == 1 ? 0.0 : -sensor.fov / 2 + sensor.fov * double(i) / double(s.ranges.size() - 1);
        addRay(view, s.X_WS, Vec3(std::sin(a), 0, std::cos(a)), s.ranges[i], true, out);
      }
      break;
    case SensorKind::Scanner3D: {
      const size_t n = s.points.size() / 3, stride = std::max<size_t>(1, (n + kMaxScanPoints - 1) / kMaxScanPoints);
      for (size_t k = 0; k < n; k += stride) {
        Eigen::Vector2d px;
        if (toPixels(view, Vec3(s.points[3 * k], s.points[3 * k + 1], s.points[3 * k + 2]), px)) out.points.push_back(px);
      }
      break;
    }
    case SensorKind::Switch: {
      SensorMarks::Switch m;
      m.on = s.on;
      if (toPixels(view, s.X_WS.translation(), m.at_px)) out.switches.push_back(m);
      break;
    }
    default: break;
  }
}

}  // namespace

SensorMarks projectSensorMarks(const render::CameraView& view, const Recording& recording, int frame) {
  SensorMarks out;
  const auto newest = newestSensorSamples(recording, frame);
  for (size_t i = 0; i < newest.size(); ++i)
    if (newest[i]) addSample(view, recording.sensors[i], *newest[i], out);
  return out;
}

}  // namespace graspsim::report
