#include "core/sensors/ray_cast.h"

#include <cmath>
#include <limits>

#include "core/mesh/triangle_distance.h"
#include "core/physics/contact.h"

namespace graspsim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Ray against an axis-aligned box centred at the origin (slab method); entry distance.
double rayBox(const Vec3& o, const Vec3& d, const Vec3& half) {
  double t0 = -kInf, t1 = kInf;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (std::abs(o[k]) > half[k]) return kInf;
      continue;
    }
    double a = (-half[k] - o[k]) / d[k], b = (half[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return (t0 <= t1 && t1 >= 0) ? (t0 >= 0 ? t0 : 0.0) : kInf;
}

double raySphere(const Vec3& o, const Vec3& d, const Vec3& c, double r) {
  const Vec3 oc = o - c;
  const double b = oc.dot(d), cc = oc.squaredNorm() - r * r;
  const double disc = b * b - cc;
  if (disc < 0) return kInf;
  const double s = std::sqrt(disc);
  const double t0 = -b - s, t1 = -b + s;
  return t0 >= 0 ? t0 : (t1 >= 0 ? 0.0 : kInf);
}

// Infinite cylinder about z, then clipped to |z| <= h/2; plus the caps when `caps`.
double rayCylinder(const Vec3& o, const Vec3& d, double r, double h, bool caps) {
  double best = kInf;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-15) {
    const double b = o.x() * d.x() + o.y() * d.y(), c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0) {
      const double t = (-b - std::sqrt(disc)) / a;
      if (t >= 0 && std::abs(o.z() + t * d.z()) <= h / 2) best = t;
    }
  }
  if (caps && std::abs(d.z()) > 1e-15) {
    for (double zc : {-h / 2, h / 2}) {
      const double t = (zc - o.z()) / d.z();
      const Vec3 p = o + t * d;
      if (t >= 0 && p.x() * p.x() + p.y() * p.y() <= r * r) best = std::min(best, t);
    }
  }
  return best;
}

double rayShape(const Shape& shape, const Vec3& o, const Vec3& d) {
  if (auto* b = std::get_if<BoxShape>(&shape)) return rayBox(o, d, b->size / 2);
  if (auto* s = std::get_if<SphereShape>(&shape)) return raySphere(o, d, Vec3::Zero(), s->radius);
  if (auto* c = std::get_if<CylinderShape>(&shape)) return rayCylinder(o, d, c->radius, c->length, true);
  if (auto* c = std::get_if<CapsuleShape>(&shape))
    return std::min({rayCylinder(o, d, c->radius, c->length, false), raySphere(o, d, Vec3(0, 0, c->length / 2), c->radius),
                     raySphere(o, d, Vec3(0, 0, -c->length / 2), c->radius)});
  if (auto* m = std::get_if<MeshShape>(&shape)) {
    double best = kInf;
    const Eigen::AlignedBox3d box = m->mesh->bounds();
    if (rayBox(o - box.center(), d, box.sizes() / 2 + Vec3::Constant(1e-9)) == kInf) return kInf;
    for (const auto& t : m->mesh->triangles)
      best = std::min(best, rayTriangleHit(o, d, m->mesh->vertices[t[0]], m->mesh->vertices[t[1]], m->mesh->vertices[t[2]]));
    return best;
  }
  return kInf;
}

Pose sensorPose(const SceneModel& m, const SimState& s, int sensor) {
  return s.X_WF[m.sensors[sensor].frame] * m.sensors[sensor].X_FS;
}
}  // namespace

std::optional<RayHit3> castRay(const SceneModel& model, const SimState& state, const Vec3& o, const Vec3& d,
                               double t_min, double t_max, int ignore_body) {
  std::optional<RayHit3> best;
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    if (static_cast<int>(b) == ignore_body) continue;
    const Pose& X_WB = state.X_WF[model.bodies[b].frame];
    for (size_t g = 0; g < model.bodies[b].geometries.size(); ++g) {
      const Geometry& geom = model.bodies[b].geometries[g];
      const Pose X_GW = (X_WB * geom.X_BG).inverse();
      // Start the ray at t_min so a sensor inside its own housing does not see it.
      const Vec3 o0 = o + t_min * d;
      const double t = rayShape(geom.shape, X_GW * o0, X_GW.linear() * d) + t_min;
      if (t <= t_max && (!best || t < best->distance)) best = RayHit3{t, static_cast<int>(b), static_cast<int>(g), o + t * d};
    }
  }
  return best;
}

double readRange1D(const SceneModel& m, const SimState& s, int sensor) {
  const auto& p = std::get<Range1DParams>(m.sensors[sensor].params);
  const Pose X = sensorPose(m, s, sensor);
  const auto hit = castRay(m, s, X.translation(), X.linear().col(2), p.min_range, p.max_range, m.sensors[sensor].body);
  return hit ? hit->distance : std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> readLineScan(const SceneModel& m, const SimState& s, int sensor) {
  const auto& p = std::get<LineScannerParams>(m.sensors[sensor].params);
  const Pose X = sensorPose(m, s, sensor);
  std::vector<double> out(p.rays);
  for (int i = 0; i < p.rays; ++i) {
    const double a = p.rays == 1 ? 0.0 : -p.fov / 2 + p.fov * i / (p.rays - 1);
    const Vec3 d = X.linear() * Vec3(std::sin(a), 0, std::cos(a));  // in the sensor's x-z plane
    const auto hit = castRay(m, s, X.translation(), d, p.min_range, p.max_range, m.sensors[sensor].body);
    out[i] = hit ? hit->distance : std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

std::vector<double> readScanner3D(const SceneModel& m, const SimState& s, int sensor, std::vector<Vec3>* points) {
  const auto& p = std::get<Scanner3DParams>(m.sensors[sensor].params);
  const Pose X = sensorPose(m, s, sensor);
  // A pinhole grid like the camera's: pixel centres at integer coordinates.
  const double fx = (p.width / 2.0) / std::tan(p.fov_x / 2), fy = (p.height / 2.0) / std::tan(p.fov_y / 2);
  std::vector<double> depth(static_cast<size_t>(p.width) * p.height, std::numeric_limits<double>::quiet_NaN());
  if (points) points->clear();
  for (int v = 0; v < p.height; ++v) {
    for (int u = 0; u < p.width; ++u) {
      const Vec3 ray_C((u - (p.width - 1) / 2.0) / fx, (v - (p.height - 1) / 2.0) / fy, 1.0);
      const Vec3 d = X.linear() * ray_C.normalized();
      const auto hit = castRay(m, s, X.translation(), d, p.min_range, p.max_range, m.sensors[sensor].body);
      if (!hit) continue;
      depth[static_cast<size_t>(v) * p.width + u] = hit->distance / ray_C.norm();  // camera z, like the renderer
      if (points) points->push_back(hit->point);
    }
  }
  return depth;
}

bool readSwitch(const SceneModel& m, int sensor, const std::vector<Contact>& contacts) {
  const Sensor& s = m.sensors[sensor];
  const auto& p = std::get<SwitchParams>(s.params);
  const int target = p.target.empty() ? -1 : m.findBody(p.target);
  for (const Contact& c : contacts) {
    const int other = c.body_a == s.body ? c.body_b : c.body_b == s.body ? c.body_a : -2;
    if (other == -2 || (target >= 0 && other != target)) continue;
    if (c.normal_force > p.threshold || (p.threshold == 0 && c.depth >= 0)) return true;
  }
  return false;
}

}  // namespace graspsim
