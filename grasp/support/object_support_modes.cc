#include "grasp/support/object_support_modes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "core/kinematics/forward.h"
#include "core/sim/simulator.h"
#include "grasp/support/body_points.h"
#include "grasp/support/hull_faces.h"
#include "grasp/support/pose_symmetry.h"
#include "grasp/support/support_poses.h"

namespace graspsim {

namespace {

// Bump when the computation changes: every stored file then reads as stale.
constexpr int kAlgorithmVersion = 1;
// Two poses closer than this fraction of the object's size everywhere are the same pose.
constexpr double kSameVertexFraction = 1e-3;
// A pose counts as resting in the reference engine when it turns and moves less than this.
constexpr double kMaxSettleRotation = 0.05;  // [rad]
constexpr double kMaxSettleShift = 0.01;     // [m]

void hashBytes(std::uint64_t& h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;  // FNV-1a
}

void hashDouble(std::uint64_t& h, double v) { hashBytes(h, &v, sizeof v); }

// The hull's vertices (what a pose comparison needs), in the body frame.
std::vector<Vec3> hullVertices(const std::vector<Vec3>& points) {
  std::vector<int> ids;
  for (const HullFace& f : hullFaces(points)) ids.insert(ids.end(), f.vertices.begin(), f.vertices.end());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<Vec3> out;
  for (int i : ids) out.push_back(points[i]);
  return out;
}

// Quasi-static poses merged up to symmetry, most probable first.
std::vector<SupportMode> distinctPoses(const SceneModel& m, int body, const std::vector<SupportPose>& poses) {
  const std::vector<Vec3> hull = hullVertices(bodyHullPoints(m, body));
  const Vec3& com = m.bodies[body].mass.com;
  double size = 0;
  for (const Vec3& p : hull) size = std::max(size, (p - com).norm());
  const double tol = std::max(1e-6, kSameVertexFraction * size);
  std::vector<SupportMode> out;
  for (const SupportPose& p : poses) {
    auto same = std::find_if(out.begin(), out.end(), [&](const SupportMode& k) { return samePoseUpToYaw(hull, com, k.X_WB, p.X_WB, tol); });
    if (same != out.end()) {
      same->probability += p.probability;
      ++same->copies;
      continue;
    }
    SupportMode mode;
    mode.X_WB = p.X_WB;
    mode.probability = p.probability;
    mode.face_normal_B = p.face_normal_B;
    mode.faces = p.faces;
    mode.com_height = p.height_of_com;
    mode.height = bodyTopHeight(m, body, p.X_WB);
    out.push_back(mode);
  }
  std::stable_sort(out.begin(), out.end(), [](const SupportMode& a, const SupportMode& b) {
    if (std::abs(a.probability - b.probability) > 1e-12) return a.probability > b.probability;
    return a.com_height < b.com_height;
  });
  return out;
}

// Releases the mode 1 mm above the table in the reference engine and records how it moved;
// false when it did not stay put (or the engine failed).
bool settles(const SceneModelPtr& model, int body, double settle_time, SupportMode& mode) {
  const SceneModel& m = *model;
  PhysicsConfig config;
  config.engine = kSupportReferenceEngine;
  SimState s = makeInitialState(m);
  Pose start = mode.X_WB;
  start.translation().z() += 0.001;
  setFloatingPose(m, s, m.bodies[body].frame, start);
  Simulator sim(model, config, s);
  const long steps = std::lround(settle_time / config.dt);
  bool ok = true;
  for (long i = 0; i < steps && ok; ++i) ok = sim.step();
  const Pose& end = sim.bodyStates()[body].X_WB;
  mode.settle_rotation = rotationDistance(start.linear(), end.linear());
  mode.settle_shift = (end.translation() - start.translation()).norm();
  return ok && mode.settle_rotation < kMaxSettleRotation && mode.settle_shift < kMaxSettleShift;
}

std::string tippedReason(const SupportMode& mode) {
  std::ostringstream s;
  s << std::setprecision(3) << "tipped over in " << kSupportReferenceEngine << " (rotated " << mode.settle_rotation
    << " rad, moved " << mode.settle_shift * 1000 << " mm)";
  return s.str();
}

}  // namespace

std::string supportGeometryKey(const SceneModel& model, int body) {
  std::uint64_t h = 14695981039346656037ull;
  hashBytes(h, &kAlgorithmVersion, sizeof kAlgorithmVersion);
  for (const Vec3& p : bodyHullPoints(model, body))
    for (int k = 0; k < 3; ++k) hashDouble(h, p[k]);
  for (int k = 0; k < 3; ++k) hashDouble(h, model.bodies[body].mass.com[k]);
  hashDouble(h, model.bodies[body].mass.mass);
  std::ostringstream s;
  s << "fnv1a64:" << std::hex << std::setw(16) << std::setfill('0') << h;
  return s.str();
}

double bodyTopHeight(const SceneModel& model, int body, const Pose& X_WB) {
  double top = -1e300;
  for (const Vec3& p : bodyHullPoints(model, body)) top = std::max(top, (X_WB * p).z());
  return top;
}

ObjectSupportModes computeObjectSupportModes(const SceneModelPtr& model, int body, double settle_time) {
  const SceneModel& m = *model;
  ObjectSupportModes out;
  out.object = m.bodies.at(body).name;
  out.geometry_key = supportGeometryKey(m, body);
  out.reference_engine = kSupportReferenceEngine;
  for (SupportMode& mode : distinctPoses(m, body, computeSupportPoses(m, body))) {
    if (!settles(model, body, settle_time, mode)) {
      out.dropped.push_back({mode.probability, mode.face_normal_B, tippedReason(mode)});
      continue;
    }
    mode.rank = static_cast<int>(out.modes.size());
    out.modes.push_back(mode);
  }
  return out;
}

}  // namespace graspsim
