// Private to core/physics/bullet: conversions between our Eigen types and Bullet's (double
// precision build, so every conversion is exact).
#pragma once

#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include "core/common/math.h"

namespace graspsim::bullet_detail {

static_assert(sizeof(btScalar) == sizeof(double), "graspsim needs Bullet's double-precision build (bullet-float64)");

inline btVector3 toBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Vec3 toEigen(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

inline btMatrix3x3 toBt(const Mat3& R) {
  return btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
}
inline Mat3 toEigen(const btMatrix3x3& B) {
  Mat3 R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = B[i][j];
  return R;
}

inline btTransform toBt(const Pose& X) { return btTransform(toBt(Mat3(X.linear())), toBt(Vec3(X.translation()))); }
inline Pose toEigen(const btTransform& T) {
  Pose X = Pose::Identity();
  X.linear() = toEigen(T.getBasis());
  X.translation() = toEigen(T.getOrigin());
  return X;
}

}  // namespace graspsim::bullet_detail
