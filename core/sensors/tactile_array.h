// Simulated Weiss-type tactile arrays, computed from engine-independent contacts (written once for
// every engine, like MuJoCo's touch_grid). Rigid-body engines report a few contact points per
// touching pair; the elastic layer over the real sensor spreads each point load over neighbouring
// cells. We model that spread as a Gaussian point-spread function integrated exactly over each
// cell, so a point load lights a blurred spot and the cells' forces sum to the load (minus what
// falls off the pad's edge). Three or more contact points against the same geometry are the
// engine's samples of one flat contact patch: their load is spread uniformly over the points'
// convex hull instead. Then: clamp at the cells' maximum pressure, first-order low-pass, optional
// output frame rate (the frame holds in between), and the readings' imperfections (noise, offsets,
// dead cells, quantisation, noise floor: core/sensors/tactile_noise.h) on each output frame.
// A curved pad (core/sensors/pad_surface.h) does all of this on its unrolled surface.
#pragma once

#include <cstdint>
#include <vector>

#include "core/physics/contact.h"
#include "core/sensors/pad_surface.h"
#include "core/sensors/tactile_noise.h"
#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim {

struct TactileFrame {
  int rows = 0, cols = 0;
  std::vector<float> pressure;  // (rows*cols) [Pa], cell (i, j) at index i*cols + j (i along pad x)
  double total_force = 0;       // [N] sum of pressure * cell area
  // Pressure-weighted contact centroid in the pad frame [m]: on a curved pad the weighted mean of
  // the cells' arc coordinates, mapped onto the surface (so it lies on the arc).
  Vec3 centroid_P = Vec3::Zero();
  Vec3 centroid_W = Vec3::Zero();  // the same in the world
  Vec3 normal_W = Vec3::UnitZ();   // the pad's outward normal in the world (curved: at the centroid)
  int active_cells = 0;         // cells above active_threshold
  double time = 0;              // [s] when this frame was produced
};

class TactileArray {
 public:
  // seed: the run's seed, combined with the sensor index for the pad's noise (tactile_noise.h).
  TactileArray(const SceneModel& model, int sensor, uint64_t seed = 1);

  // Advance by dt with the contacts of the last step; poses from state.X_WF.
  void update(const SimState& state, const ContactList& contacts, double dt);
  void reset();
  const TactileFrame& frame() const { return output_; }  // at the configured frame rate
  int sensor() const { return sensor_; }
  int body() const { return body_; }
  double cellArea() const { return params_.pitch_x * params_.pitch_y; }
  // Cells count as active above this pressure [Pa] (SDHLibrary counts raw values above 10).
  static constexpr double active_threshold = 100.0;

  // Instantaneous per-cell forces [N] from contacts, before clamping and filtering (for tests).
  const std::vector<double>& rawCellForces() const { return raw_force_; }

 private:
  void spread(const Vec3& p_P, double force);
  // Spreads `total` uniformly over the convex hull of the points; false if the hull is degenerate.
  bool spreadPatch(const std::vector<std::pair<Eigen::Vector2d, double>>& points, double total);
  void gatherLoads(const Pose& X_WP, const ContactList& contacts);
  void finishFrame(const Pose& X_WP, double time);

  const SceneModel& model_;
  int sensor_, body_;
  TactileParams params_;
  PadSurface surface_;
  TactileNoise noise_;
  std::vector<double> raw_force_;  // (rows*cols) this step
  std::vector<double> filtered_;   // (rows*cols) low-passed pressure [Pa]
  std::vector<double> reading_;    // (rows*cols) the last frame's readings [Pa]
  TactileFrame output_;
  double since_output_ = 0;
  bool first_ = true;
};

// All tactile arrays of a scene, updated together.
class TactileSystem {
 public:
  // seed: the run's seed (a trial's), for the pads' noise.
  explicit TactileSystem(const SceneModel& model, uint64_t seed = 1);
  void update(const SimState& state, const ContactList& contacts, double dt);
  void reset();
  const std::vector<TactileArray>& arrays() const { return arrays_; }
  const TactileArray* find(const std::string& sensor_name) const;

 private:
  const SceneModel& model_;
  std::vector<TactileArray> arrays_;
};

}  // namespace graspsim
