// The sensing surface of a tactile pad: flat (the pad frame's x-y plane) or a cylinder of radius R
// touching that plane at the pad centre (a curved fingertip). Cells are laid out on the unrolled
// surface: (u, v) are arc lengths along the pad's x and y, so the flat pad's formulas hold for
// both. For a cylinder whose axis runs along y (bending along x), with centre (0, 0, -R):
//   point(u, v) = (R sin(u/R), v, R cos(u/R) - R), normal(u, v) = (sin(u/R), 0, cos(u/R));
// an axis along x bends along y the same way. A point is located by the angle it subtends about
// the axis (its arc length u = R·theta) and its height above the surface along the normal there.
#pragma once

#include "core/common/math.h"
#include "core/scene/sensor_params.h"

namespace graspsim {

struct SurfacePoint {
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();  // arc lengths along the pad's x and y [m]
  double height = 0;                              // along the outward normal, > 0 outside [m]
  Vec3 normal_P = Vec3::UnitZ();                  // outward normal there, pad frame
};

class PadSurface {
 public:
  explicit PadSurface(const TactileParams& p);
  bool curved() const { return radius_ > 0; }
  SurfacePoint locate(const Vec3& p_P) const;
  Vec3 point(const Eigen::Vector2d& uv) const;   // pad frame [m]
  Vec3 normal(const Eigen::Vector2d& uv) const;  // pad frame, unit
  // Centre of cell (i, j) on the unrolled surface.
  Eigen::Vector2d cellCentre(int i, int j) const {
    return Eigen::Vector2d((i - (rows_ - 1) / 2.0) * pitch_x_, (j - (cols_ - 1) / 2.0) * pitch_y_);
  }

 private:
  double radius_;      // [m] 0: flat
  int bend_;           // the pad axis (0: x, 1: y) along which the surface bends
  int rows_, cols_;
  double pitch_x_, pitch_y_;
};

}  // namespace graspsim
