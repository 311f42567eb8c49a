#include "core/sensors/pad_surface.h"

#include <cmath>

namespace graspsim {

PadSurface::PadSurface(const TactileParams& p)
    : radius_(p.curvature_radius), bend_(p.curvature_axis == TactileParams::Axis::Y ? 0 : 1),
      rows_(p.rows), cols_(p.cols), pitch_x_(p.pitch_x), pitch_y_(p.pitch_y) {}

SurfacePoint PadSurface::locate(const Vec3& p_P) const {
  SurfacePoint s;
  if (!curved()) {
    s.uv = p_P.head<2>();
    s.height = p_P.z();
    return s;
  }
  // In the bending plane: the point's offset from the cylinder's axis.
  const double across = p_P[bend_], up = p_P.z() + radius_;
  const double theta = std::atan2(across, up);
  s.uv = p_P.head<2>();
  s.uv[bend_] = radius_ * theta;
  s.height = std::hypot(across, up) - radius_;
  s.normal_P = normal(s.uv);
  return s;
}

Vec3 PadSurface::point(const Eigen::Vector2d& uv) const {
  if (!curved()) return Vec3(uv.x(), uv.y(), 0);
  const double theta = uv[bend_] / radius_;
  Vec3 p(uv.x(), uv.y(), radius_ * std::cos(theta) - radius_);
  p[bend_] = radius_ * std::sin(theta);
  return p;
}

Vec3 PadSurface::normal(const Eigen::Vector2d& uv) const {
  if (!curved()) return Vec3::UnitZ();
  const double theta = uv[bend_] / radius_;
  Vec3 n(0, 0, std::cos(theta));
  n[bend_] = std::sin(theta);
  return n;
}

}  // namespace graspsim
