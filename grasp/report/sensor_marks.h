// The range and switch sensors of a recording as marks over a report snapshot: each sensor's
// newest sample at the snapshot's frame projected into its picture (range and line-scan rays from
// the sensor to their hits, 3D-scan points, switches with their state).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/sim/recording.h"
#include "render/camera.h"

namespace graspsim::report {

struct SensorMarks {
  struct Ray {
    Eigen::Vector2d from_px, to_px;
    bool hit = true;  // false: a range ray out to max_range, nothing within range
  };
  struct Switch {
    Eigen::Vector2d at_px;
    bool on = false;
  };
  std::vector<Ray> rays;                // range1d and line_scanner rays
  std::vector<Eigen::Vector2d> points;  // scanner3d hits (at most kMaxScanPoints, evenly thinned)
  std::vector<Switch> switches;
  bool empty() const { return rays.empty() && points.empty() && switches.empty(); }
};

constexpr size_t kMaxScanPoints = 4000;  // per snapshot: enough to show the cloud's shape

SensorMarks projectSensorMarks(const render::CameraView& view, const Recording& recording, int frame);

}  // namespace graspsim::report
