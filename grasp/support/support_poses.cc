#include "grasp/support/support_poses.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

#include "grasp/support/body_points.h"
#include "grasp/support/face_probability.h"
#include "grasp/support/hull_faces.h"

namespace graspsim {

namespace {

// Union–find over face indices, for resting-mode families.
struct Families {
  std::vector<int> parent;
  explicit Families(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int root(int i) { return parent[i] == i ? i : parent[i] = root(parent[i]); }
  void join(int a, int b) { parent[root(a)] = root(b); }
};

// Stable faces that share an edge (two hull points) and nearly a normal are one resting mode.
void joinAdjacentStableFaces(const std::vector<HullFace>& faces, const std::vector<FaceAnalysis>& an,
                             double family_angle, Families& families) {
  std::map<int, std::vector<int>> faces_of_point;
  for (int f = 0; f < static_cast<int>(faces.size()); ++f)
    if (an[f].stable)
      for (int v : faces[f].vertices) faces_of_point[v].push_back(f);
  std::map<std::pair<int, int>, int> shared;
  for (const auto& [v, list] : faces_of_point)
    for (size_t i = 0; i < list.size(); ++i)
      for (size_t j = i + 1; j < list.size(); ++j) ++shared[{list[i], list[j]}];
  const double cos_family = std::cos(family_angle);
  for (const auto& [pair, count] : shared)
    if (count >= 2 && faces[pair.first].normal.dot(faces[pair.second].normal) >= cos_family)
      families.join(pair.first, pair.second);
}

// The pose resting `face` on z = 0 with the COM above the origin: the smallest rotation taking
// the face's outward normal to −z (any yaw about z would do as well), then lift to the lowest point.
SupportPose restingPose(const HullFace& face, const FaceAnalysis& an, const std::vector<Vec3>& points,
                        const Vec3& com) {
  SupportPose pose;
  const Mat3 R = Quat::FromTwoVectors(face.normal, -Vec3::UnitZ()).toRotationMatrix();
  double lowest = std::numeric_limits<double>::infinity();
  for (const Vec3& p : points) lowest = std::min(lowest, (R * p).z());
  const Vec3 c = R * com;
  pose.X_WB.linear() = R;
  pose.X_WB.translation() = Vec3(-c.x(), -c.y(), -lowest);
  pose.face_normal_B = face.normal;
  pose.height_of_com = c.z() - lowest;
  pose.stability_margin = an.margin;
  pose.face_area = face.area;
  pose.face_B = face.polygon;
  return pose;
}

void checkInputs(const std::vector<Vec3>& points, const Vec3& com) {
  if (points.size() < 4) throw std::invalid_argument("needs at least 4 surface points");
  for (const Vec3& p : points)
    if (!p.allFinite()) throw std::invalid_argument("surface points must be finite");
  if (!com.allFinite()) throw std::invalid_argument("centre of mass must be finite");
}

}  // namespace

std::vector<SupportPose> computeSupportPoses(const std::vector<Vec3>& points_B, const Vec3& com_B,
                                             const SupportOptions& options) {
  checkInputs(points_B, com_B);
  const std::vector<HullFace> faces = hullFaces(points_B, {options.coplanar_angle, options.coplanar_distance});
  double size = 0;
  for (const Vec3& p : points_B) size = std::max(size, (p - com_B).norm());
  for (const HullFace& f : faces)
    if (f.offset - f.normal.dot(com_B) <= 1e-9 * size)
      throw std::invalid_argument("centre of mass is not strictly inside the convex hull");

  const std::vector<FaceAnalysis> an = analyseFaces(faces, points_B, com_B, options.min_margin);

  const int n = static_cast<int>(faces.size());
  Families families(n);
  if (options.merge_families) joinAdjacentStableFaces(faces, an, options.family_angle, families);
  // Per family: the member with the lowest COM stands for it, since on a gently curved surface the
  // object rolls towards its lowest resting place (more probable among equal heights).
  std::map<int, std::vector<int>> members;
  for (int f = 0; f < n; ++f)
    if (an[f].stable) members[families.root(f)].push_back(f);
  std::vector<SupportPose> poses;
  for (const auto& [root, list] : members) {
    int best = list.front();
    double total = 0;
    for (int f : list) {
      total += an[f].probability;
      if (an[f].height < an[best].height - 1e-9 ||
          (an[f].height <= an[best].height + 1e-9 && an[f].probability > an[best].probability + 1e-12))
        best = f;
    }
    SupportPose pose = restingPose(faces[best], an[best], points_B, com_B);
    pose.probability = total;
    pose.faces = static_cast<int>(list.size());
    poses.push_back(std::move(pose));
  }
  std::stable_sort(poses.begin(), poses.end(), [](const SupportPose& a, const SupportPose& b) {
    if (std::abs(a.probability - b.probability) > 1e-12) return a.probability > b.probability;
    return a.height_of_com < b.height_of_com;
  });
  return poses;
}

std::vector<SupportPose> computeSupportPoses(const SceneModel& model, int body, const SupportOptions& options) {
  const std::vector<Vec3> points = bodyHullPoints(model, body, options.circle_segments);
  const Body& b = model.bodies[body];
  if (!(b.mass.mass > 0)) throw InputError(b.loc, "body '" + b.name + "' has no mass: support poses need a rigid body");
  try {
    return computeSupportPoses(points, b.mass.com, options);
  } catch (const std::invalid_argument& e) {
    throw InputError(b.loc, "body '" + b.name + "': support poses: " + e.what());
  }
}

}  // namespace graspsim
