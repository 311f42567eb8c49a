// The report's 3D snapshots: the hand and object rendered at chosen instants from one viewpoint
// (so the pictures compare), with the contact forces on the object projected into each picture.
// Plain C++ over the Renderer; the report draws the force arrows on top in 2D, so fingers never
// hide them.
#pragma once

#include <string>
#include <vector>

#include "core/sim/recording.h"
#include "grasp/report/recorded_scene.h"
#include "grasp/report/sensor_marks.h"
#include "grasp/report/trial_data.h"
#include "render/image.h"
#include "render/renderer.h"

namespace graspsim::report {

struct Snapshot {
  std::string key;    // the instant's key ("first_touch", ...)
  std::string label;
  double time = 0;  // [s] of the frame shown
  render::ImageRGB8 image;
  struct Arrow {
    Eigen::Vector2d tail_px, head_px;  // head at the contact point, tail outside along -force
    double force = 0;                  // [N]
  };
  std::vector<Arrow> forces;  // hand-on-object contact forces (hand-on-anything without an object)
  SensorMarks sensors;        // the scene's range and switch sensors at this frame (none in most trials)
};

struct SnapshotSet {
  std::vector<Snapshot> shots;  // one per instant with a frame
  double newtons_per_metre = 0; // arrow scale used in every shot (world length = force / this)
};

// One viewpoint framing the hand and object over all instants: from the front-left, 20 degrees
// above the horizontal, vertical field of view 35 degrees.
render::CameraView snapshotView(const Eigen::AlignedBox3d& focus_W, int width, int height);

SnapshotSet renderSnapshots(render::Renderer& renderer, const RecordedScene& scene, const Recording& recording,
                            const std::vector<ReportInstant>& instants, int width, int height);

}  // namespace graspsim::report
