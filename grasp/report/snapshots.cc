#include "grasp/report/snapshots.h"

#include <algorithm>
#include <cmath>

namespace graspsim::report {

namespace {

constexpr double kFovY = 35.0 * kPi / 180.0;
constexpr double kAzimuth = -55.0 * kPi / 180.0;  // from +x towards -y: in front of the SDH's open side
constexpr double kElevation = 20.0 * kPi / 180.0;
constexpr double kMinFocusRadius = 0.06;  // [m] keeps a tiny object from filling the picture
constexpr double kMaxFocusRadius = 0.5;   // [m] a whole robot cell would show the hand as a speck
constexpr double kLongestArrow = 0.45;    // of the focus radius
constexpr double kObjectNearHand = 0.3;   // [m] between box centres: the object is framed with the hand

double focusRadius(const Eigen::AlignedBox3d& focus_W) {
  return std::clamp(focus_W.isEmpty() ? 0.0 : 0.5 * focus_W.diagonal().norm(), kMinFocusRadius, kMaxFocusRadius);
}

bool involvesTarget(const RecordedScene& scene, const Contact& c) {
  const int object = scene.objectBody();
  const bool hand_a = scene.isHandBody(c.body_a), hand_b = scene.isHandBody(c.body_b);
  if (object >= 0) return (hand_a && c.body_b == object) || (hand_b && c.body_a == object);
  return hand_a != hand_b;
}

// Force on the object (or on the non-hand body) at a contact.
Vec3 forceOnTarget(const RecordedScene& scene, const Contact& c) {
  const bool target_is_b = scene.objectBody() >= 0 ? c.body_b == scene.objectBody() : !scene.isHandBody(c.body_b);
  return target_is_b ? c.force_on_b() : Vec3(-c.force_on_b());
}

}  // namespace

render::CameraView snapshotView(const Eigen::AlignedBox3d& focus_W, int width, int height) {
  render::CameraView view;
  view.name = "report snapshot";
  render::CameraIntrinsics& K = view.intrinsics;
  K.width = width;
  K.height = height;
  K.fy = K.fx = 0.5 * height / std::tan(0.5 * kFovY);
  K.cx = 0.5 * (width - 1);
  K.cy = 0.5 * (height - 1);
  const Vec3 target = focus_W.isEmpty() ? Vec3(Vec3::Zero()) : Vec3(focus_W.center());
  const double radius = focusRadius(focus_W);
  const double half_fov = 0.5 * std::min(kFovY, 2 * std::atan(0.5 * width / K.fx));
  const double distance = 1.05 * radius / std::sin(half_fov);
  K.near = std::max(0.005, 0.2 * (distance - radius));
  K.far = distance + 20 * radius + 5;
  const Vec3 back(std::cos(kElevation) * std::cos(kAzimuth), std::cos(kElevation) * std::sin(kAzimuth),
                  std::sin(kElevation));
  // OpenCV axes: z along the view, x to the right, y down.
  const Vec3 z = -back, x = z.cross(Vec3::UnitZ()).normalized(), y = z.cross(x);
  Mat3 R;
  R << x, y, z;
  view.X_WC = makePose(target + distance * back, R);
  return view;
}

SnapshotSet renderSnapshots(render::Renderer& renderer, const RecordedScene& scene, const Recording& recording,
                            const std::vector<ReportInstant>& instants, int width, int height) {
  SnapshotSet out;
  // Frame the hand over all instants, and the object where it is near the hand: an object
  // thrown away by a blow-up would otherwise shrink everything to a dot.
  Eigen::AlignedBox3d focus;
  double max_force = 0;
  for (const ReportInstant& i : instants) {
    if (i.frame < 0) continue;
    const RecordedFrame& f = recording.frames[i.frame];
    const RecordedScene::Focus parts = scene.focusBounds(f);
    focus.extend(parts.hand);
    if (!parts.object.isEmpty() &&
        (parts.hand.isEmpty() || (parts.object.center() - parts.hand.center()).norm() < kObjectNearHand))
      focus.extend(parts.object);
    for (const Contact& c : f.contacts)
      if (involvesTarget(scene, c)) max_force = std::max(max_force, forceOnTarget(scene, c).norm());
  }
  if (focus.isEmpty() && !instants.empty() && instants.front().frame >= 0)
    focus = scene.at(recording.frames[instants.front().frame]).bounds_W;
  const render::CameraView view = snapshotView(focus, width, height);
  render::RenderOptions options = render::presetOptions(render::RenderPreset::Report);
  // Pictures only: no depth, so 2 x 2 samples a pixel are enough to smooth the edges. The preset's
  // 3 x 3 cost more than twice as much on llvmpipe, the report's largest part (docs/performance.md,
  // "When the finger joints stop").
  options.read_depth = false;
  options.supersampling = 2;
  // The key light's map covers the whole scene (robot cell and table): at 1024 texels a texel is
  // one to one and a half millimetres, about a snapshot's pixel at the hand. With the shadow
  // filter's four taps (render/shaders.cc) this took `graspsim report` of a soda-can trial from
  // about 1.0 to 0.8 s of CPU against the preset's 2048 and nine taps, with no visible difference
  // (docs/performance.md, "Report shadows and build time").
  options.shadow_map_size = 1024;
  const double radius = focusRadius(focus);
  out.newtons_per_metre = max_force > 0 ? max_force / (kLongestArrow * radius) : 0;

  for (const ReportInstant& i : instants) {
    if (i.frame < 0) continue;
    const RecordedFrame& f = recording.frames[i.frame];
    Snapshot s;
    s.key = i.key;
    s.label = i.label;
    s.time = f.time;
    s.image = renderer.render(scene.at(f), view, options).rgb;
    for (const Contact& c : f.contacts) {
      if (!involvesTarget(scene, c) || out.newtons_per_metre <= 0) continue;
      const Vec3 force = forceOnTarget(scene, c);
      const render::PixelPoint head = render::project(view, c.p_W),
                                tail = render::project(view, c.p_W - force / out.newtons_per_metre);
      if (head.depth <= 0 || tail.depth <= 0) continue;
      s.forces.push_back({Eigen::Vector2d(tail.u, tail.v), Eigen::Vector2d(head.u, head.v), force.norm()});
    }
    s.sensors = projectSensorMarks(view, recording, i.frame);
    out.shots.push_back(std::move(s));
  }
  return out;
}

}  // namespace graspsim::report
