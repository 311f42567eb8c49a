#include "core/physics/bullet/triangle_reach.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/triangle_distance.h"

namespace graspsim::bullet_detail {

namespace {

// Distance from p to the segment from s to s + d [m].
double pointSegmentDistance(const Vec3& p, const Vec3& s, const Vec3& d) {
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp((p - s).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (p - (s + t * d)).norm();
}

}  // namespace

TriangleSphere TriangleSphere::of(const Vec3& a, const Vec3& b, const Vec3& c) {
  TriangleSphere s;
  s.centre = (a + b + c) / 3;
  s.radius = std::sqrt(std::max({(a - s.centre).squaredNorm(), (b - s.centre).squaredNorm(), (c - s.centre).squaredNorm()}));
  return s;
}

TriangleReach::TriangleReach(Kind kind, const Pose& X_MP, double reach)
    : kind_(kind), X_PM_(X_MP.inverse(Eigen::Isometry)), reach_(reach) {}

TriangleReach TriangleReach::sphere(const Pose& X_MP, double radius, double reach) {
  TriangleReach r(Kind::Sphere, X_MP, reach);
  r.centre_ = X_MP.translation();
  r.radius_ = radius;
  return r;
}

TriangleReach TriangleReach::capsule(const Pose& X_MP, int axis, double radius, double half_segment, double reach) {
  TriangleReach r(Kind::Capsule, X_MP, reach);
  const Vec3 half = X_MP.linear().col(axis) * half_segment;
  r.centre_ = X_MP.translation() - half;
  r.segment_ = 2 * half;
  r.radius_ = radius;
  return r;
}

TriangleReach TriangleReach::box(const Pose& X_MP, const Vec3& half_extents, double reach) {
  TriangleReach r(Kind::Box, X_MP, reach);
  r.half_ = half_extents;
  return r;
}

TriangleReach TriangleReach::cylinder(const Pose& X_MP, int axis, double radius, double half_length, double reach) {
  TriangleReach r(Kind::Cylinder, X_MP, reach);
  r.axis_ = axis;
  r.radius_ = radius;
  r.half_length_ = half_length;
  return r;
}

double TriangleReach::distanceToPrimitive(const Vec3& p) const {
  switch (kind_) {
    case Kind::Sphere:
      return (p - centre_).norm() - radius_;
    case Kind::Capsule:
      return pointSegmentDistance(p, centre_, segment_) - radius_;
    case Kind::Box:
      return ((X_PM_ * p).cwiseAbs() - half_).cwiseMax(0.0).norm();
    case Kind::Cylinder: {
      const Vec3 q = X_PM_ * p;
      const double across = std::hypot(q[(axis_ + 1) % 3], q[(axis_ + 2) % 3]);
      return std::hypot(std::max(0.0, across - radius_), std::max(0.0, std::abs(q[axis_]) - half_length_));
    }
    case Kind::None:
      break;
  }
  return 0;
}

bool TriangleReach::outOfReach(const TriangleSphere& sphere, const Vec3& a, const Vec3& b, const Vec3& c) const {
  if (kind_ == Kind::None) return false;
  return distanceToPrimitive(sphere.centre) - sphere.radius > reach_ || sharplyOutOfReach(a, b, c);
}

bool TriangleReach::sharplyOutOfReach(const Vec3& a, const Vec3& b, const Vec3& c) const {
  if (kind_ == Kind::Capsule)
    return segmentTriangleDistance(centre_, centre_ + segment_, a, b, c) - radius_ > reach_;
  if (kind_ != Kind::Box) return false;
  const Vec3 pa = X_PM_ * a, pb = X_PM_ * b, pc = X_PM_ * c;
  for (int i = 0; i < 3; ++i) {
    const double lo = std::min({pa[i], pb[i], pc[i]}), hi = std::max({pa[i], pb[i], pc[i]});
    if (lo - half_[i] > reach_ || -half_[i] - hi > reach_) return true;
  }
  return false;
}

}  // namespace graspsim::bullet_detail
