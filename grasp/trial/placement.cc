#include "grasp/trial/placement.h"

#include <cmath>
#include <random>
#include <sstream>

#include "core/common/error.h"
#include "core/common/portable_random.h"
#include "core/kinematics/forward.h"
#include "grasp/support/body_points.h"
#include "render/camera.h"

namespace graspsim {

namespace {

// A geometry counts as the table top when its highest point is within this of z = 0.
constexpr double kTableTopTolerance = 1e-3;  // [m]
// The object's image must keep this far from the image border, so its blob is whole.
constexpr double kImageMargin = 4;  // [px]
// Draws tried before a region is declared unusable for an object.
constexpr int kMaxDraws = 200;

[[noreturn]] void badField(const std::string& field, const std::string& what) {
  throw InputError(SourceLoc{"placements", 0}, "'" + field + "' " + what);
}

// The world-frame box of one geometry of a body posed at X_WB.
Eigen::AlignedBox3d worldBounds(const Geometry& g, const Pose& X_WB) {
  const Eigen::AlignedBox3d b = shapeBounds(g.shape);
  Eigen::AlignedBox3d out;
  for (int k = 0; k < 8; ++k) out.extend(X_WB * g.X_BG * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
  return out;
}

// 64-bit FNV-1a of the object's name, then splitmix64 over it with the seed and the index: a
// stream seed that depends on nothing else.
uint64_t placementStreamSeed(uint64_t seed, const std::string& object, int index) {
  uint64_t h = 0xCBF29CE484222325ull;
  for (unsigned char c : object) h = (h ^ c) * 0x100000001B3ull;
  return splitmix64(splitmix64(h ^ splitmix64(seed)) ^ static_cast<uint64_t>(index));
}

}  // namespace

void PlacementSampling::validate() const {
  if (count < 1 || count > 100) badField("count", "must be in 1..100");
  for (auto [lo, hi, name] : {std::tuple{x_min, x_max, "x"}, {y_min, y_max, "y"}, {yaw_min, yaw_max, "yaw"}}) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) badField(name, "must be finite numbers");
    if (lo > hi) badField(name, "must be [low, high] with low <= high");
  }
  if (yaw_max - yaw_min > 2 * kPi + 1e-12) badField("yaw", "spans more than a full turn (2 pi)");
}

Pose placedPose(const ObjectPlacement& p, const Pose& X_centre) {
  Pose move = Pose::Identity();
  move.linear() = Eigen::AngleAxisd(p.yaw, Vec3::UnitZ()).toRotationMatrix();
  move.translation() = Vec3(p.x, p.y, 0);
  return move * X_centre;  // the support pose has its centre of mass on the z axis: a turn in place
}

PlacementCheck::PlacementCheck(SceneModelPtr model, int object, SimState home, const std::string& camera)
    : model_(std::move(model)), object_(object), home_(std::move(home)), camera_(camera) {
  const SceneModel& m = *model_;
  forwardKinematics(m, home_);
  points_B_ = bodyHullPoints(m, object_);
  for (int b = 0; b < static_cast<int>(m.bodies.size()); ++b) {
    if (m.bodies[b].kind != BodyKind::Fixed) continue;
    for (const Geometry& g : m.bodies[b].geometries) {
      const Eigen::AlignedBox3d box = worldBounds(g, home_.X_WF[m.bodies[b].frame]);
      if (std::abs(box.max().z()) > kTableTopTolerance) continue;
      table_top_.extend(box.min().head<2>());
      table_top_.extend(box.max().head<2>());
      table_.addBody(b);
    }
  }
  world_ = std::make_unique<CollisionWorld>(model_);
}

PlacementCheck::~PlacementCheck() = default;

std::string PlacementCheck::problem(const Pose& X_WO) const {
  const SceneModel& m = *model_;
  if (table_.empty()) return "the scene has no table top (a fixed geometry whose top is at z = 0)";
  SimState s = home_;
  setFloatingPose(m, s, m.bodies[object_].frame, X_WO);
  forwardKinematics(m, s);
  const render::CameraView view = render::cameraViewFromSensor(m, s, camera_);
  const auto& K = view.intrinsics;
  for (const Vec3& p_B : points_B_) {
    const Vec3 p = X_WO * p_B;
    if (!table_top_.contains(p.head<2>())) return "part of the object is off the table top";
    const render::PixelPoint px = render::project(view, p);
    if (px.depth <= 0 || px.u < kImageMargin - 0.5 || px.v < kImageMargin - 0.5 || px.u > K.width - 0.5 - kImageMargin ||
        px.v > K.height - 0.5 - kImageMargin)
      return "part of the object is outside the camera's image";
  }
  world_->update(s);
  BodySet others = BodySet::allExcept(m, BodySet(table_).addBody(object_));
  if (world_->inCollision(BodySet::ofBody(object_), others)) return "the object touches something other than the table";
  return "";
}

ObjectPlacement samplePlacement(const PlacementSampling& sampling, uint64_t seed, const std::string& object, int index,
                                const Pose& X_centre, const PlacementCheck& check) {
  ObjectPlacement p;
  p.index = index;
  if (index == 0 && sampling.first_centred) {
    const std::string problem = check.problem(placedPose(p, X_centre));
    if (!problem.empty()) badField("first_centred", "the table centre does not work for '" + object + "': " + problem);
    return p;
  }
  std::mt19937_64 rng(placementStreamSeed(seed, object, index));
  auto between = [&rng](double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53); };
  std::string last;
  for (int draw = 0; draw < kMaxDraws; ++draw) {
    p.x = between(sampling.x_min, sampling.x_max);
    p.y = between(sampling.y_min, sampling.y_max);
    p.yaw = between(sampling.yaw_min, sampling.yaw_max);
    last = check.problem(placedPose(p, X_centre));
    if (last.empty()) return p;
  }
  std::ostringstream msg;
  msg << "no placement of '" << object << "' in the region passed the checks in " << kMaxDraws << " draws (last: " << last << ")";
  throw InputError(SourceLoc{"placements", 0}, msg.str());
}

}  // namespace graspsim
