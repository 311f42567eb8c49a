// The points whose convex hull is (a tessellation of) a body's convex hull, in the body frame:
// mesh vertices, box corners, and circles of `circle_segments` points on spheres, cylinders and
// capsules. Support poses and the torque scale ρ are computed from these.
#pragma once

#include <vector>

#include "core/common/math.h"
#include "core/scene/model.h"

namespace graspsim {

// Points of one shape in its own geometry frame. Curved surfaces are sampled with points ON them
// (an inscribed polyhedron), `circle_segments` >= 8 per full circle.
std::vector<Vec3> shapeHullPoints(const Shape& shape, int circle_segments);

// Points of every geometry of a body, in the body frame (X_BG applied). Throws InputError when the
// body index is out of range or the body has no geometry.
std::vector<Vec3> bodyHullPoints(const SceneModel& model, int body, int circle_segments = 64);

}  // namespace graspsim
