// Group 2, collision: CollisionWorld (FCL) queries of a hand-sized capsule set against a bounding
// prism given as a convex polytope and as a triangle surface, and the approach planner's
// candidate verification (descent + closing collision checks + arm IK) per second.
#include <cmath>
#include <cstdio>
#include <random>

#include "bench/bench_common.h"
#include "core/collision/collision_world.h"
#include "core/io/scene_xml.h"
#include "grasp/planning/approach_planner.h"

namespace graspsim::bench {
namespace {

// An SDH-sized capsule set: a palm and three fingers of two links each (7 capsules), one kinematic
// body, palm at z = 0.2, fingertips reaching down to z ~ 0.03.
const char* kHand = R"(<graspsim>
  <body name="hand" kind="kinematic" pos="0 0 0.2">
    <geom type="capsule" radius="0.03" length="0.06" rpy="1.5708 0 0"/>
    <geom type="capsule" radius="0.009" length="0.0865" pos="0.038 0 -0.08"/>
    <geom type="capsule" radius="0.009" length="0.0685" pos="0.038 0 -0.15"/>
    <geom type="capsule" radius="0.009" length="0.0865" pos="-0.019 0.033 -0.08"/>
    <geom type="capsule" radius="0.009" length="0.0685" pos="-0.019 0.033 -0.15"/>
    <geom type="capsule" radius="0.009" length="0.0865" pos="-0.019 -0.033 -0.08"/>
    <geom type="capsule" radius="0.009" length="0.0685" pos="-0.019 -0.033 -0.15"/>
  </body>
</graspsim>)";

Contour2D circleContour(double r, int n) {
  Contour2D c;
  for (int i = 0; i < n; ++i) c.points.emplace_back(r * std::cos(2 * kPi * i / n), r * std::sin(2 * kPi * i / n));
  return c;
}

Contour2D rectangle(double cx, double cy, double w, double h, double yaw) {
  Contour2D c;
  const Vec2 corners[4] = {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
  const Eigen::Rotation2Dd R(yaw);
  for (const auto& p : corners) c.points.push_back(Vec2(cx, cy) + R * p);
  return c;
}

}  // namespace

void runCollisionGroup(const Options& o, std::vector<Row>& rows) {
  // ---- capsule set vs prism
  CollisionWorld world(loadSceneString(kHand));
  BoundingVolume prism;
  prism.contour = circleContour(0.035, 24);  // a can-sized object's prism, 24 sides
  prism.zmax = 0.12;
  const auto mesh = std::make_shared<TriMesh>(prism.mesh());
  const int convex = world.addExtraGeometry("prism_convex", MeshShape{mesh, "bench", nullptr, {}}, Pose::Identity(), ExtraMode::Convex);
  const int surface = world.addExtraGeometry("prism_surface", MeshShape{mesh, "bench", nullptr, {}}, Pose::Identity(), ExtraMode::Surface);
  const BodySet hand = BodySet::ofBody(world.model().body("hand"));
  const BodySet setC = BodySet::ofExtra(convex), setS = BodySet::ofExtra(surface);

  // Random prism poses in a ±10 cm cube around the fingers, random yaw: a mix of hits and misses.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.1, 0.1), yaw(-kPi, kPi);
  std::vector<Pose> poses(4096);
  for (auto& X : poses) {
    X = Pose::Identity();
    X.linear() = Eigen::AngleAxisd(yaw(rng), Vec3::UnitZ()).toRotationMatrix();
    X.translation() = Vec3(u(rng), u(rng), 0.05 + u(rng) * 0.5);
  }
  int hitsC = 0, hitsS = 0;
  for (const auto& X : poses) {
    world.setExtraPose(convex, X), world.setExtraPose(surface, X);
    hitsC += world.inCollision(hand, setC);
    hitsS += world.inCollision(hand, setS);
  }
  size_t k = 0;
  volatile double sink = 0;
  auto collideC = [&](long n) {
    for (long i = 0; i < n; ++i) {
      world.setExtraPose(convex, poses[k++ & 4095]);
      sink = sink + world.inCollision(hand, setC);
    }
  };
  auto collideS = [&](long n) {
    for (long i = 0; i < n; ++i) {
      world.setExtraPose(surface, poses[k++ & 4095]);
      sink = sink + world.inCollision(hand, setS);
    }
  };
  auto distC = [&](long n) {
    for (long i = 0; i < n; ++i) {
      world.setExtraPose(convex, poses[k++ & 4095]);
      sink = sink + world.distance(hand, setC).distance;
    }
  };
  auto distS = [&](long n) {
    for (long i = 0; i < n; ++i) {
      world.setExtraPose(surface, poses[k++ & 4095]);
      sink = sink + world.distance(hand, setS).distance;
    }
  };
  struct Q {
    const char* name;
    std::function<void(long)> convex, surface;
  } queries[] = {{"inCollision (bool)", collideC, collideS}, {"distance", distC, distS}};
  double collide_convex_s = 0;
  for (const Q& q : queries) {
    const long nc = calibrate(q.convex, o.warmup_seconds(), 64);
    const long ns = calibrate(q.surface, o.warmup_seconds(), 64);
    const double f = o.run_seconds() / o.warmup_seconds();
    std::vector<double> vc, vs, ratio;
    for (int r = 0; r < o.runs(); ++r) {
      const double tc = timePer(q.convex, static_cast<long>(nc * f));
      const double ts = timePer(q.surface, static_cast<long>(ns * f));
      vc.push_back(1 / tc), vs.push_back(1 / ts), ratio.push_back(ts / tc);
    }
    char note[160];
    std::snprintf(note, sizeof note, "7 capsules vs 24-sided prism (%zu tris), 4096 poses; hits %d%% convex, %d%% surface",
                  mesh->numTriangles(), hitsC * 100 / 4096, hitsS * 100 / 4096);
    rows.push_back({"collision", std::string(q.name) + ", ExtraMode::Surface", "queries/s", Stats::of(vs), "", {}, note});
    rows.push_back({"collision", std::string(q.name) + ", ExtraMode::Convex", "queries/s", Stats::of(vc),
                    "convex/surface speed", Stats::of(ratio), note});
    if (collide_convex_s == 0) collide_convex_s = 1 / Stats::of(vc).median;
    std::fprintf(stderr, "  %-20s convex %.0f q/s, surface %.0f q/s\n", q.name, Stats::of(vc).median,
                 Stats::of(vs).median);
  }

  // ---- approach candidates verified per second
  const SceneModelPtr cell = loadScene(std::string(GRASPSIM_ASSET_DIR) + "/scenes/robot_cell.xml");
  PlannerConfig config;
  config.zmin = 0.036, config.zmax = 0.10;  // the paper set's blind limits, fixed so runs compare
  const ApproachPlanner planner(cell, config);
  BoundingVolume box;
  box.contour = rectangle(0.0, 0.0, 0.06, 0.06, 0.3);
  box.zmax = config.zmax;
  const Contour2D section = box.crossSection(config.h_touch);
  std::uniform_real_distribution<double> xy(-config.xy_radius, config.xy_radius), th(0, 2 * kPi), ph(0, config.phi_max);
  std::vector<Approach> candidates;
  for (int tries = 0; tries < 20000 && candidates.size() < 64; ++tries) {
    Approach a;
    a.x = xy(rng), a.y = xy(rng), a.theta = th(rng), a.phi = ph(rng);
    a.objective = evaluateApproach(section, planner.hand().fingerPaths(a.x, a.y, a.theta, a.phi), config.weights);
    if (!a.objective.valid) continue;
    a.z = planner.hand().palmHeightForTouch(config.h_touch);
    candidates.push_back(a);
  }
  int status[4] = {0, 0, 0, 0};
  for (Approach a : candidates) {
    planner.verify(a, box);
    ++status[static_cast<int>(a.status)];
  }
  size_t ci = 0;
  auto verifyN = [&](long n) {
    for (long i = 0; i < n; ++i) {
      Approach a = candidates[ci++ % candidates.size()];
      planner.verify(a, box);
    }
  };
  const long nv = calibrate(verifyN, o.warmup_seconds(), 4);
  const double f = o.run_seconds() / o.warmup_seconds();
  std::vector<double> rate, ratio;
  for (int r = 0; r < o.runs(); ++r) {
    const double tv = timePer(verifyN, std::max(1L, static_cast<long>(nv * f)));
    const double tq = timePer(collideC, 2000);
    rate.push_back(1 / tv), ratio.push_back(tv / tq);
  }
  char note[200];
  std::snprintf(note, sizeof note,
                "%zu valid candidates on a 6x6 cm box contour (robot_cell); accepted %d, collision %d, unreachable %d, missed %d",
                candidates.size(), status[0], status[2], status[3], status[1]);
  rows.push_back({"collision", "approach candidates verified (ApproachPlanner::verify)", "candidates/s", Stats::of(rate),
                  "verify time / one convex inCollision", Stats::of(ratio), note});
  std::fprintf(stderr, "  verify: %.0f candidates/s (%s)\n", Stats::of(rate).median, note);
  (void)collide_convex_s;
}

}  // namespace graspsim::bench
