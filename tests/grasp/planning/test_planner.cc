// Approach planning on known shapes: the chosen approach must be what geometry says is right.
#include <gtest/gtest.h>

#include "core/io/scene_xml.h"
#include "grasp/planning/approach_planner.h"
#include "grasp/trial/database_heights.h"

namespace graspsim {
namespace {

SceneModelPtr robotCell() {
  static SceneModelPtr m = loadScene(std::string(GRASPSIM_ASSET_DIR) + "/scenes/robot_cell.xml");
  return m;
}

Contour2D rectangle(double cx, double cy, double w, double h, double yaw = 0) {
  Contour2D c;
  const Vec2 corners[4] = {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
  const Eigen::Rotation2Dd R(yaw);
  for (const auto& p : corners) c.points.push_back(Vec2(cx, cy) + R * p);
  return c;
}

Contour2D circle(double cx, double cy, double r, int n = 64) {
  Contour2D c;
  for (int i = 0; i < n; ++i) c.points.emplace_back(cx + r * std::cos(2 * kPi * i / n), cy + r * std::sin(2 * kPi * i / n));
  return c;
}

const Vec3 kCamera(0, 0, 1.0);

// The blind planner as trials run it: zmin and zmax from the paper set of the database.
PlannerConfig paperConfig() {
  PlannerConfig config;
  resolveDatabaseHeights(config, GRASPSIM_ASSET_DIR, "paper");
  return config;
}

TEST(Contour, AreaCentroidAndRayHits) {
  const Contour2D r = rectangle(0.1, -0.05, 0.06, 0.04);
  EXPECT_NEAR(r.area(), 0.0024, 1e-15);
  EXPECT_TRUE(r.centroid().isApprox(Vec2(0.1, -0.05), 1e-12));
  const auto hit = firstHit(r, Vec2(0.0, -0.05), Vec2(1, 0));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.x(), 0.07, 1e-12);
  EXPECT_TRUE(hit->outward_normal.isApprox(Vec2(-1, 0), 1e-12));
  EXPECT_EQ(triangulate(r).size(), 2u);
}

// Convex pieces covering a polygon: each convex and counter-clockwise, their areas summing to the
// polygon's, every inner point in exactly one of them; at most 2r + 1 pieces for r reflex vertices
// (each diagonal left is needed at a reflex vertex, at most two per vertex).
void expectConvexPartition(const Contour2D& c, size_t expected_max) {
  const auto pieces = convexPartition(c);
  ASSERT_FALSE(pieces.empty());
  EXPECT_LE(pieces.size(), expected_max);
  double area = 0;
  std::vector<Contour2D> polygons;
  for (const auto& piece : pieces) {
    Contour2D p;
    for (int i : piece) p.points.push_back(c.points[i]);
    EXPECT_GT(p.signedArea(), 0) << "counter-clockwise";
    for (size_t k = 0; k < p.size(); ++k)
      EXPECT_GE(cross2(p.points[(k + 1) % p.size()] - p.points[k], p.points[(k + 2) % p.size()] - p.points[(k + 1) % p.size()]),
                -1e-15)
          << "convex";
    area += p.area();
    polygons.push_back(p);
  }
  EXPECT_NEAR(area, c.area(), 1e-12 * c.area());
  // A grid of points strictly off every piece's edges: inside the polygon in one piece, else none.
  Eigen::AlignedBox2d box;
  for (const Vec2& q : c.points) box.extend(q);
  for (int i = 0; i < 41; ++i)
    for (int j = 0; j < 41; ++j) {
      const Vec2 q = box.min() + Vec2((i + 0.37) / 41.0, (j + 0.61) / 41.0).cwiseProduct(box.sizes());
      int in = 0;
      for (const Contour2D& p : polygons) in += p.contains(q);
      EXPECT_EQ(in, c.contains(q) ? 1 : 0) << q.transpose();
    }
}

TEST(Contour, ConvexPartitionKeepsFewPiecesThatCoverThePolygonOnce) {
  expectConvexPartition(circle(0, 0, 0.03, 64), 1);  // convex: one piece, not 62 triangles
  Contour2D ell;  // an L: one reflex vertex
  ell.points = {{0, 0}, {0.1, 0}, {0.1, 0.03}, {0.03, 0.03}, {0.03, 0.1}, {0, 0.1}};
  expectConvexPartition(ell, 2);
  Contour2D star;  // 7 spikes: 7 reflex vertices
  for (int i = 0; i < 14; ++i) {
    const double r = i % 2 ? 0.015 : 0.05, a = 2 * kPi * i / 14;
    star.points.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  expectConvexPartition(star, 2 * 7 + 1);
  // A cup seen from above: a disc with a handle, clockwise on input.
  Contour2D cup = circle(0, 0, 0.04, 90);
  cup.points.erase(cup.points.begin(), cup.points.begin() + 6);
  cup.points.insert(cup.points.begin(), {{0.039, -0.008}, {0.06, -0.01}, {0.065, 0.0}, {0.06, 0.01}, {0.039, 0.008}});
  std::reverse(cup.points.begin(), cup.points.end());
  Contour2D ccw = cup;
  ccw.makeCounterClockwise();
  expectConvexPartition(ccw, 5);
}

TEST(ApproachObjective, ZeroForThreeFingersPushingAlongTheInwardNormalsThroughTheCentroid) {
  // Three paths at 120 degrees pointing at the centre of a circle: orthogonal, balanced, simultaneous.
  const Contour2D c = circle(0, 0, 0.03, 720);
  std::vector<FingerPath> paths;
  for (int i = 0; i < 3; ++i) {
    const Vec2 d(std::cos(2 * kPi * i / 3), std::sin(2 * kPi * i / 3));
    paths.push_back({-0.08 * d, d});
  }
  const ObjectiveResult r = evaluateApproach(c, paths, {});
  ASSERT_TRUE(r.valid);
  EXPECT_LT(r.terms.f2d, 1e-4);
  // Shift the paths sideways: torque appears.
  for (auto& p : paths) p.open_point += 0.01 * Vec2(-p.direction.y(), p.direction.x());
  EXPECT_GT(evaluateApproach(c, paths, {}).terms.torque, 0.1);
}

TEST(ApproachPlanner, BoxIsGraspedWithFingersNormalToItsFaces) {
  PlannerConfig config = paperConfig();
  config.global_samples = 1500;
  const ApproachPlanner planner(robotCell(), config);
  const PlanResult plan = planner.plan(rectangle(0.0, 0.0, 0.06, 0.06, 0.3), kCamera);
  ASSERT_TRUE(plan.found()) << "verified " << plan.verified << ", collisions " << plan.rejected_collision
                            << ", unreachable " << plan.rejected_unreachable;
  const Approach& a = plan.chosen();
  for (const FingerTouch& t : a.objective.touches) {
    const double angle = std::acos(std::clamp(-t.direction.dot(t.normal), -1.0, 1.0));
    EXPECT_LT(angle, 5 * kPi / 180) << "finger at " << t.point.transpose();
  }
  EXPECT_EQ(a.arm_q.size(), 7u);
  EXPECT_GE(plan.arm_path.size(), 3u);
  // For inspection: every verified candidate kept; the chosen hand posed from above the volume
  // down to grasp height, then through each closing step, the fingertips closing inwards.
  EXPECT_EQ(static_cast<int>(plan.verified_candidates.size()), plan.verified);
  ASSERT_EQ(plan.chosen_poses.size(), static_cast<size_t>(config.closing_steps + 2));
  const Vec2 centre(a.x, a.y);
  EXPECT_GT(plan.chosen_poses.front().palm_W.z(), config.zmax + config.descent_clearance);
  EXPECT_NEAR(plan.chosen_poses[1].palm_W.z(), a.z, 1e-9);
  EXPECT_LT((plan.chosen_poses[1].palm_W.head<2>() - centre).norm(), 1e-9);
  auto distal = [&](const HandPose& p, const std::string& name) {
    for (const auto& [n, X] : p.bodies)
      if (n == name) return Vec2(X.translation().head<2>());
    ADD_FAILURE() << "no body " << name << " in pose " << p.label;
    return Vec2(0, 0);
  };
  for (const std::string finger : {"sdh_f1_distal", "sdh_f2_distal", "sdh_thumb_distal"})
    EXPECT_LT((distal(plan.chosen_poses.back(), finger) - centre).norm(), (distal(plan.chosen_poses[1], finger) - centre).norm())
        << finger << " closes towards the hand centre";
  std::cout << "box: f2D " << a.objective.terms.f2d << " phi " << a.phi << " in " << plan.seconds << " s, "
            << plan.verified << " verified\n";
}

TEST(ApproachPlanner, CylinderGetsCentricGripOrBalancedParallelGrip) {
  PlannerConfig config = paperConfig();
  config.global_samples = 1500;
  const ApproachPlanner planner(robotCell(), config);
  const PlanResult plan = planner.plan(circle(0.02, -0.01, 0.033), kCamera);
  ASSERT_TRUE(plan.found());
  const Approach& a = plan.chosen();
  const bool centric = std::abs(a.phi - kPi / 3) < 0.1;
  const bool balanced_parallel = a.phi < 0.1 && std::abs(a.objective.terms.torque_signed) < 0.05;
  EXPECT_TRUE(centric || balanced_parallel) << "phi " << a.phi << " E_T " << a.objective.terms.torque;
  EXPECT_LT(std::abs(a.objective.terms.torque_signed), 0.05);
}

TEST(ApproachPlanner, RejectsDescentIntoTheVolumeAndUnreachableApproaches) {
  PlannerConfig config = paperConfig();
  const ApproachPlanner planner(robotCell(), config);
  // A small block right under finger 1's proximal link (between its base and its open fingertip):
  // its touch point is outside the block, but the link comes down onto the block's volume.
  const std::vector<FingerPath> paths = planner.hand().fingerPaths(0, 0, 0, kPi / 3);
  const Vec2 under_link = -0.068 * paths[0].direction;  // the link crosses zmax ~0.07 m out; the tip opens at ~0.08 m
  BoundingVolume v;
  v.contour = rectangle(under_link.x(), under_link.y(), 0.012, 0.012);
  v.zmax = config.zmax;
  Approach descent;
  descent.phi = kPi / 3;
  descent.z = planner.hand().palmHeightForTouch(config.h_touch);
  descent.objective.valid = true;
  for (const auto& p : paths) descent.objective.touches.push_back({p.open_point, p.direction, p.open_point, -p.direction, 0.003});
  planner.verify(descent, v);
  EXPECT_EQ(descent.status, CandidateStatus::Collision) << descent.detail;
  EXPECT_NE(descent.detail.find("descent"), std::string::npos) << descent.detail;
  // Where: finger 1's proximal link meets the volume, within the block's footprint, at or below zmax.
  EXPECT_EQ(descent.rejection.phase, "descent");
  EXPECT_GE(descent.rejection.palm_z, descent.z);
  ASSERT_FALSE(descent.rejection.hits.empty());
  for (const CollisionHit& hit : descent.rejection.hits) {
    EXPECT_EQ(hit.link, "sdh_f1_proximal");
    EXPECT_EQ(hit.obstacle, "bounding_volume");
    EXPECT_LT((hit.point_W.head<2>() - under_link).cwiseAbs().maxCoeff(), 0.006 + 0.003) << hit.point_W.transpose();
    EXPECT_LE(hit.point_W.z(), config.zmax + 0.003);
  }
  // The same hand with the block moved away from every finger is accepted.
  v.contour = rectangle(0.3, 0.3, 0.012, 0.012);
  Approach clear = descent;
  planner.verify(clear, v);
  EXPECT_EQ(clear.status, CandidateStatus::Accepted) << clear.detail;
  EXPECT_TRUE(clear.rejection.phase.empty());
  EXPECT_TRUE(clear.rejection.hits.empty());

  // Far beyond the arm's reach (0.9 m from the table centre, 1.35 m from the arm's base).
  BoundingVolume far_v;
  far_v.contour = rectangle(0.9, 0.0, 0.05, 0.05);
  far_v.zmax = config.zmax;
  Approach far;
  far.x = 0.9, far.y = 0, far.theta = 0, far.phi = kPi / 3;
  far.objective = evaluateApproach(far_v.crossSection(config.h_touch), planner.hand().fingerPaths(0.9, 0, 0, kPi / 3),
                                   config.weights);
  ASSERT_TRUE(far.objective.valid) << far.objective.invalid_reason;
  far.z = planner.hand().palmHeightForTouch(config.h_touch);
  planner.verify(far, far_v);
  EXPECT_EQ(far.status, CandidateStatus::Unreachable) << far.detail;
  EXPECT_EQ(far.rejection.phase, "arm_reach");
  EXPECT_TRUE(far.rejection.hits.empty());
}

TEST(ApproachPlanner, SameSeedSameResultForAnyThreadCount) {
  PlannerConfig one = paperConfig();
  one.global_samples = 600;
  PlannerConfig two = one;
  two.threads = 2;
  const Contour2D c = rectangle(0.01, 0.02, 0.05, 0.08, 0.7);
  const PlanResult a = ApproachPlanner(robotCell(), one).plan(c, kCamera);
  const PlanResult b = ApproachPlanner(robotCell(), two).plan(c, kCamera);
  ASSERT_TRUE(a.found());
  ASSERT_EQ(a.ranked.size(), b.ranked.size());
  EXPECT_EQ(a.chosen().x, b.chosen().x);
  EXPECT_EQ(a.chosen().theta, b.chosen().theta);
  EXPECT_EQ(a.chosen().score, b.chosen().score);
  EXPECT_EQ(a.verified, b.verified);
}

}  // namespace
}  // namespace graspsim
