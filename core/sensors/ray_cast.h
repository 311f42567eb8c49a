// Ray casts against a scene's geometry at a state: what the range sensors (1D range, line
// scanner, 3D scanner) measure. Exact for boxes, spheres, cylinders and capsules; meshes are
// tested triangle by triangle (Moller-Trumbore), which is fine for sensor-sized ray counts.
#pragma once

#include <optional>
#include <vector>

#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim {

struct RayHit3 {
  double distance = 0;  // along the unit direction [m]
  int body = -1, geometry = -1;
  Vec3 point = Vec3::Zero();
};

// First hit of the ray o + t d (t in [t_min, t_max], d unit) against every body except `ignore_body`.
std::optional<RayHit3> castRay(const SceneModel& model, const SimState& state, const Vec3& o, const Vec3& d,
                               double t_min, double t_max, int ignore_body = -1);

// The range sensors' readings (NaN where nothing is within range), in their sensor frames.
double readRange1D(const SceneModel& model, const SimState& state, int sensor);
std::vector<double> readLineScan(const SceneModel& model, const SimState& state, int sensor);  // (rays) ranges
// Depth image (camera z, row-major height x width, NaN for no hit) and the points in the world.
std::vector<double> readScanner3D(const SceneModel& model, const SimState& state, int sensor,
                                  std::vector<Vec3>* points_W = nullptr);

// On/off switch: its body touches anything (or its target) with a normal force above threshold.
struct Contact;
bool readSwitch(const SceneModel& model, int sensor, const std::vector<Contact>& contacts);

}  // namespace graspsim
