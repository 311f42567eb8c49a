// The view cone in the real scene (docs/placements.md): an object placed off the table centre is
// seen by the overhead camera, its blob gives the cone, the cone holds the real object and is
// tighter than the prism, and the approach planned with it never collides with the real object:
// not on the descent with the fingers open or with the arm at the grasp pose, and nothing but the
// fingertips while the fingers close up to the touch (the planner's own rule for the volume).
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "core/collision/collision_world.h"
#include "core/kinematics/forward.h"
#include "core/kinematics/ik.h"
#include "grasp/support/body_points.h"
#include "grasp/trial/trial_phases.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

struct PlannedScene {
  TrialConfig cfg;
  TrialSetup setup;
  PlanResult plan;
};

PlannedScene planAt(const std::string& object, ObjectPlacement placement, const std::string& dir) {
  TrialConfig cfg;
  cfg.object.name = object;
  cfg.engine = "";  // support pose without settling: this test is about geometry
  cfg.placement = placement;
  cfg.planner.volume = BoundingVolumeKind::ViewCone;
  cfg.planner.global_samples = 1200;
  cfg.planner.max_verified = 150;
  fs::create_directories(dir);
  TrialSetup setup = setupTrial(cfg, GRASPSIM_ASSET_DIR, dir);
  const SimState home = homeState(setup, cfg);
  const Perception seen = perceivePhase(setup, home, dir);
  EXPECT_TRUE(seen.blob.found) << seen.blob.problem;
  PlanResult plan = planPhase(setup, cfg, seen, dir);
  return {cfg, std::move(setup), std::move(plan)};
}

// Robot states along the chosen approach, each checked against the real object.
class RealSceneCheck {
 public:
  explicit RealSceneCheck(const PlannedScene& p)
      : p_(p), m_(*p.setup.scene.model), world_(p.setup.scene.model), state_(homeState(p.setup, p.cfg)) {
    const int arm = m_.device(p.cfg.planner.arm_device);
    robot_ = BodySet::ofDevice(m_, arm).add(p.setup.hand_set);
    tips_ = BodySet{};
    for (int i = 0; i < p.setup.hand.numFingers(); ++i) tips_.addBody(m_.frames[p.setup.hand.distalFrame(i)].body);
    hand_but_tips_ = p.setup.hand_set;
    hand_but_tips_.remove(tips_);
  }
  // Whether `set` touches the object with the arm at q and the fingers at closing fraction `frac`
  // of their planned touch.
  bool touches(const std::vector<double>& q, double frac, const BodySet& set) {
    const Approach& a = p_.plan.chosen();
    std::vector<double> s(a.closing.size());
    for (size_t i = 0; i < s.size(); ++i) s[i] = frac * a.closing[i];
    setDeviceDofs(m_, state_, m_.device(p_.cfg.planner.arm_device), Eigen::Map<const VecX>(q.data(), 7));
    p_.setup.hand.setHandJoints(state_, a.phi, s);
    forwardKinematics(m_, state_);
    world_.update(state_);
    return world_.inCollision(set, BodySet::ofBody(p_.setup.object));
  }
  const BodySet& robot() const { return robot_; }
  const BodySet& handButTips() const { return hand_but_tips_; }

 private:
  const PlannedScene& p_;
  const SceneModel& m_;
  CollisionWorld world_;
  SimState state_;
  BodySet robot_, tips_, hand_but_tips_;
};

void expectApproachFreeOfTheObject(const PlannedScene& p) {
  ASSERT_TRUE(p.plan.found()) << p.plan.rejected_collision << " collide, " << p.plan.rejected_unreachable << " unreachable";
  RealSceneCheck check(p);
  const auto& path = p.plan.arm_path;
  ASSERT_GE(path.size(), 3u);
  for (size_t k = 0; k < path.size(); ++k) EXPECT_FALSE(check.touches(path[k], 0.0, check.robot())) << "descent pose " << k;
  // Closing up to the touch: the fingertips close onto the object (the planner lets them into the
  // volume, whose boundary they touch); no other part of the hand may reach it.
  for (double frac : {0.25, 0.5, 0.75, 0.9, 1.0})
    EXPECT_FALSE(check.touches(path.back(), frac, check.handButTips())) << "closing " << frac;
  // The check is not blind: closing on past the touch, the fingers do reach the object.
  EXPECT_TRUE(check.touches(path.back(), 1.6, check.robot())) << "closing past the touch";
}

// The object's hull points lie in the cone's cross-section at their height (to a pixel and a half,
// the blob's resolution, ~2 mm), and the cone's top is smaller than the prism's.
void expectConeHoldsTheObject(const PlannedScene& p) {
  const BoundingVolume& cone = p.plan.volume;
  ASSERT_EQ(cone.kind, BoundingVolumeKind::ViewCone);
  const SceneModel& m = *p.setup.scene.model;
  for (const Vec3& p_B : bodyHullPoints(m, p.setup.object)) {
    const Vec3 q = p.setup.mode.X_WB * p_B;
    const Contour2D section = cone.crossSection(std::clamp(q.z(), 0.0, cone.zmax));
    EXPECT_TRUE(section.contains(q.head<2>()) || boundaryDistance(section, q.head<2>()) < 0.002)
        << "object point " << q.transpose() << " is " << boundaryDistance(section, q.head<2>()) << " m outside";
  }
  EXPECT_LT(cone.crossSection(cone.zmax).area(), 0.85 * cone.contour.area());
}

TEST(ViewConeInTheScene, OffCentreApproachesAreCollisionFreeWithTheRealObject) {
  const std::string root = (fs::temp_directory_path() / ("graspsim_view_cone_" + std::to_string(::getpid()))).string();
  const std::vector<std::pair<std::string, ObjectPlacement>> cases = {
      {"soda_can", {0.09, 0.11, 0.0, 0}}, {"block", {-0.08, -0.1, 0.6, 0}}, {"bottle", {0.06, -0.11, -0.4, 0}}};
  int k = 0;
  for (const auto& [object, placement] : cases) {
    SCOPED_TRACE(object);
    const PlannedScene p = planAt(object, placement, root + "/" + std::to_string(k++));
    expectConeHoldsTheObject(p);
    expectApproachFreeOfTheObject(p);
    // Off-centre, the cone leans towards the optical axis: its top is not the prism's.
    const Vec2 c = p.plan.volume.contour.centroid();
    const Vec2 top = p.plan.volume.crossSection(p.plan.volume.zmax).centroid();
    EXPECT_GT((c - top).norm(), 0.5 * c.norm() * p.plan.volume.zmax);
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace graspsim
