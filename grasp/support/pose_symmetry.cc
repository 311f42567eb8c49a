#include "grasp/support/pose_symmetry.h"

#include <algorithm>
#include <cmath>

namespace graspsim {

namespace {

// The hull's vertices in the world with the COM moved onto the z axis (its height kept).
std::vector<Vec3> centredVertices(const std::vector<Vec3>& hull_B, const Vec3& com_B, const Pose& X_WB) {
  const Vec3 c = X_WB * com_B;
  std::vector<Vec3> out;
  out.reserve(hull_B.size());
  for (const Vec3& p : hull_B) out.push_back(X_WB * p - Vec3(c.x(), c.y(), 0));
  return out;
}

// Invariant under yaw: the sorted heights of the vertices, compared element by element.
bool sameHeights(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double tol) {
  if (a.size() != b.size()) return false;
  std::vector<double> za, zb;
  for (const Vec3& p : a) za.push_back(p.z());
  for (const Vec3& p : b) zb.push_back(p.z());
  std::sort(za.begin(), za.end());
  std::sort(zb.begin(), zb.end());
  for (size_t i = 0; i < za.size(); ++i)
    if (std::abs(za[i] - zb[i]) > tol) return false;
  return true;
}

// Every point of `a` turned by `yaw` has its own point of `b` within tol (greedy matching, which
// is exact when tol is below half the smallest distance between vertices).
bool matchesAfterYaw(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double yaw, double tol) {
  const Mat3 R = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  std::vector<bool> used(b.size(), false);
  for (const Vec3& p : a) {
    const Vec3 q = R * p;
    bool found = false;
    for (size_t j = 0; j < b.size() && !found; ++j)
      if (!used[j] && (b[j] - q).norm() <= tol) used[j] = found = true;
    if (!found) return false;
  }
  return true;
}

}  // namespace

bool samePoseUpToYaw(const std::vector<Vec3>& hull_B, const Vec3& com_B, const Pose& A, const Pose& B, double tol) {
  const std::vector<Vec3> a = centredVertices(hull_B, com_B, A), b = centredVertices(hull_B, com_B, B);
  if (std::abs((A * com_B).z() - (B * com_B).z()) > tol || !sameHeights(a, b, tol)) return false;
  // The yaw, if any, takes A's vertex farthest from the axis onto a vertex of B at the same
  // radius and height: try each such vertex.
  size_t far = 0;
  for (size_t i = 1; i < a.size(); ++i)
    if (a[i].head<2>().norm() > a[far].head<2>().norm()) far = i;
  const double r = a[far].head<2>().norm();
  if (r <= tol) return true;  // every vertex on the axis: the heights say it all
  for (const Vec3& q : b) {
    if (std::abs(q.head<2>().norm() - r) > tol || std::abs(q.z() - a[far].z()) > tol) continue;
    const double yaw = std::atan2(q.y(), q.x()) - std::atan2(a[far].y(), a[far].x());
    if (matchesAfterYaw(a, b, yaw, tol)) return true;
  }
  return false;
}

}  // namespace graspsim
