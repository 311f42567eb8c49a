#include "grasp/support/body_points.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"

namespace graspsim {

namespace {

// Rings of `segments` points at each latitude of a sphere of radius r centred at z = z0, upper or
// lower half (for capsules) or both; poles included.
void sphereRings(double r, double z0, int segments, int half, std::vector<Vec3>& out) {
  const int rings = 2 * std::max(1, segments / 4);  // latitude steps pole to pole, even: the equator is one
  for (int i = 0; i <= rings; ++i) {
    const double lat = kPi * (0.5 - static_cast<double>(i) / rings);  // +pi/2 … −pi/2
    if ((half > 0 && lat < 0) || (half < 0 && lat > 0)) continue;
    const double z = z0 + r * std::sin(lat), rho = r * std::cos(lat);
    if (i == 0 || i == rings) {
      out.emplace_back(0, 0, z);  // a pole is one point, not a ring of coincident ones
      continue;
    }
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * kPi * j / segments;
      out.emplace_back(rho * std::cos(a), rho * std::sin(a), z);
    }
  }
}

void ring(double r, double z, int segments, std::vector<Vec3>& out) {
  for (int j = 0; j < segments; ++j) {
    const double a = 2 * kPi * j / segments;
    out.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
}

}  // namespace

std::vector<Vec3> shapeHullPoints(const Shape& shape, int circle_segments) {
  const int n = std::max(8, circle_segments);
  std::vector<Vec3> out;
  if (const auto* box = std::get_if<BoxShape>(&shape)) {
    for (int i = 0; i < 8; ++i)
      out.emplace_back((i & 1 ? 0.5 : -0.5) * box->size.x(), (i & 2 ? 0.5 : -0.5) * box->size.y(),
                       (i & 4 ? 0.5 : -0.5) * box->size.z());
  } else if (const auto* sphere = std::get_if<SphereShape>(&shape)) {
    sphereRings(sphere->radius, 0, n, 0, out);
  } else if (const auto* cyl = std::get_if<CylinderShape>(&shape)) {
    ring(cyl->radius, -0.5 * cyl->length, n, out);
    ring(cyl->radius, 0.5 * cyl->length, n, out);
  } else if (const auto* cap = std::get_if<CapsuleShape>(&shape)) {
    sphereRings(cap->radius, 0.5 * cap->length, n, +1, out);
    sphereRings(cap->radius, -0.5 * cap->length, n, -1, out);
  } else if (const auto* mesh = std::get_if<MeshShape>(&shape)) {
    if (mesh->mesh) out = mesh->mesh->vertices;
  }
  return out;
}

std::vector<Vec3> bodyHullPoints(const SceneModel& model, int body, int circle_segments) {
  if (body < 0 || body >= static_cast<int>(model.bodies.size()))
    throw InputError(SourceLoc{model.source, 0}, "body index " + std::to_string(body) + " out of range");
  const Body& b = model.bodies[body];
  std::vector<Vec3> out;
  for (const Geometry& g : b.geometries)
    for (const Vec3& p : shapeHullPoints(g.shape, circle_segments)) out.push_back(g.X_BG * p);
  if (out.empty()) throw InputError(b.loc, "body '" + b.name + "' has no geometry to rest on");
  return out;
}

}  // namespace graspsim
