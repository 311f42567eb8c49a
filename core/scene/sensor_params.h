// Parameters of the simulated sensors a scene can declare. Behaviour lives elsewhere (core/sensors
// for contact and range sensors, render/ for cameras); the scene only says what is mounted where.
#pragma once

#include <string>
#include <variant>
#include <vector>

namespace graspsim {

// Pinhole camera. Sensor frame: looks along +z, x to the right of the image, y down (OpenCV).
struct CameraParams {
  int width = 640, height = 480;  // [px]
  double fx = 0, fy = 0;          // focal lengths [px]
  double cx = 0, cy = 0;          // principal point [px]
  double near = 0.05, far = 5.0;  // clip distances [m]
};

// Range image sensor (structured light / ToF). Looks along +z like the camera.
struct Scanner3DParams {
  int width = 160, height = 120;  // rays
  double fov_x = 1.0, fov_y = 0.75;  // full field of view [rad]
  double min_range = 0.05, max_range = 4.0;  // [m]
  double rate = 10;  // [Hz] readings per simulated second
};

// Planar scanner: rays in the sensor's x-z plane, centred on +z.
struct LineScannerParams {
  int rays = 181;
  double fov = 3.14159265358979;  // full fan angle [rad]
  double min_range = 0.02, max_range = 4.0;  // [m]
  double rate = 30;  // [Hz] readings per simulated second
};

// Single ray along +z.
struct Range1DParams {
  double min_range = 0.0, max_range = 2.0;  // [m]
  double rate = 100;  // [Hz] readings per simulated second
};

// On when the body it is mounted on touches anything (or only `target`, a body name).
struct SwitchParams {
  std::string target;      // empty: any body
  double threshold = 0.0;  // [N] normal force above which the switch is on
  double rate = 100;       // [Hz] readings per simulated second
};

// A Weiss-type tactile pad. Pad frame: origin at the pad centre on its sensing surface, z the
// outward normal (towards what it touches), x along the rows' direction (the finger), y across.
// Flat pad: cell (i, j) centre at x = (i - (rows-1)/2) * pitch_x, y = (j - (cols-1)/2) * pitch_y.
// Curved pad (curvature_radius > 0): those are arc lengths on a cylinder touching the pad frame's
// x-y plane at the origin (docs/scene-format.md gives the cell centres).
// The defaults are an ideal Weiss DSA 9205 as on the SDH: 14 x 6 cells, flat, no noise, every step.
struct TactileParams {
  int rows = 14, cols = 6;             // cells along x and along y
  double pitch_x = 0.0034, pitch_y = 0.0034;  // [m]
  double max_pressure = 250e3;         // [Pa] a cell saturates here
  double tau = 0.1;                    // [s] first-order low-pass time constant (0: none)
  double frame_rate = 0;               // [Hz] output rate (0: every step; the real DSA: <= 30)
  double spread = 0.0034;              // [m] std-dev of the elastic layer's point spread
  double depth = 0.008;                // [m] how far below the surface contacts still count
  // The readings' imperfections (all 0: an ideal sensor). Random parts come from the pad's own
  // stream (the run's seed with the sensor index), so a run is reproducible bit for bit.
  double noise = 0;                    // [Pa] std-dev of each cell's additive Gaussian noise, per frame
  double offset = 0;                   // [Pa] std-dev of each cell's fixed offset (drawn once per run)
  double dead_fraction = 0;            // fraction of cells that always read 0 (drawn once per run)
  int bits = 0;                        // readings in 2^bits - 1 steps up to max_pressure (0: continuous)
  double threshold = 0;                // [Pa] readings below this read 0 (the driver's noise floor)
  // Curved fingertip: the sensing surface is a cylinder of this radius (0: flat) whose axis runs
  // along the pad's y (it bends along x, the rows: a fingertip) or along its x.
  double curvature_radius = 0;         // [m]
  enum class Axis { X, Y };
  Axis curvature_axis = Axis::Y;
};

}  // namespace graspsim
