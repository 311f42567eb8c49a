// The free-space part of an approach (grasp/trial/free_space.h): no contact is possible before
// the steps it returns end (plus the lead time), and it ends before the arm comes near.
#include <gtest/gtest.h>

#include "core/collision/collision_world.h"
#include "core/kinematics/forward.h"
#include "core/kinematics/ik.h"
#include "grasp/trial/free_space.h"
#include "grasp/trial/trial_config.h"

namespace graspsim {
namespace {

constexpr double kDt = kTrialDt;  // [s] the step trials take

// The block in its first support mode, the robot at home, the hand open.
struct BlockCell {
  TrialSetup setup;
  SimState home;

  BlockCell() : setup(makeSetup()), home(homeState(setup, TrialConfig{})) {}

  static TrialSetup makeSetup() {
    ObjectSource block;
    block.name = "block";
    ObjectScene scene = buildObjectScene(GRASPSIM_ASSET_DIR, block);
    const SupportMode mode = supportModeOrThrow(scene, 0, "support");
    const SceneModelPtr model = scene.model;
    HandModel hand(model, HandNames{}, PlannerConfig{}.closing);
    const BodySet hand_set = BodySet::ofDevice(*model, hand.device());
    const int object = scene.object_body, arm = model->device(PlannerConfig{}.arm_device);
    return TrialSetup{std::move(scene), mode, {}, object, arm, std::move(hand), hand_set, 0.05, PlannerConfig{}};
  }

  // Arm joints putting the flange palm-down `height` [m] above the block's centre.
  VecX armAbove(double height, const VecX& seed) const {
    const SceneModel& m = *setup.scene.model;
    Pose target = Pose::Identity();
    target.linear() = rotationFromRpy(Vec3(kPi, 0, 0));
    target.translation() = setup.mode.X_WB.translation() + Vec3(0, 0, height);
    const IkResult ik = solveIk(m, home, setup.arm, m.frame(PlannerConfig{}.arm_flange), target, seed);
    EXPECT_TRUE(ik.success) << ik.failure;
    return ik.q;
  }

  // [m] the robot's distance to everything else it could touch, with the arm at q.
  double gapAt(CollisionWorld& world, const VecX& q) const {
    const SceneModel& m = *setup.scene.model;
    SimState s = home;
    setDeviceDofs(m, s, setup.arm, q);
    forwardKinematics(m, s);
    world.update(s);
    const BodySet robot = BodySet::ofDevice(m, setup.arm).add(setup.hand_set);
    return world.distance(robot, BodySet::allExcept(m, robot)).distance;
  }

  JointTrajectory path(const std::vector<VecX>& waypoints) const {
    const Device& arm = setup.scene.model->devices[setup.arm];
    VecX vmax(arm.dofs.size()), amax(arm.dofs.size());
    for (size_t k = 0; k < arm.dofs.size(); ++k) {
      vmax[k] = setup.scene.model->joints[arm.dofs[k]].limits.velocity;
      amax[k] = setup.scene.model->joints[arm.dofs[k]].limits.acceleration;
    }
    return JointTrajectory(waypoints, vmax, amax, 0.5);
  }
};

TEST(FreeSpace, NothingCanTouchBeforeTheDynamicsStartAndTheyStartBeforeTheHandArrives) {
  const BlockCell cell;
  const VecX high = cell.armAbove(0.45, VecX());
  const VecX low = cell.armAbove(0.175, high);  // fingertips down beside the block, near the table
  const JointTrajectory descent = cell.path({high, low});
  CollisionWorld world(cell.setup.scene.model);
  ASSERT_GT(cell.gapAt(world, high), 0.05) << "the descent starts in free space";
  ASSERT_LT(cell.gapAt(world, low), 0.01) << "and ends near the table or the block";

  const FreeSpaceOptions options;
  const long free = freeSpaceSteps(cell.setup, cell.home, descent, kDt, options);
  const long path_steps = static_cast<long>(descent.duration() / kDt);
  EXPECT_GT(free, path_steps / 4) << "most of a 25 cm descent is free";
  EXPECT_LT(free, path_steps);
  // Sound: every 5 steps up to the free steps plus the lead time, the robot is clear of contact.
  const long clear_until = std::min(path_steps, free + std::lround(options.lead_time / kDt));
  VecX q, qd;
  for (long k = 0; k <= clear_until; k += 5) {
    descent.sample(k * kDt, q, qd);
    ASSERT_GT(cell.gapAt(world, q), options.contact_margin) << "step " << k << " of " << free << " free";
  }
}

TEST(FreeSpace, APathLeavingTheTableIsFreeAndOneStartingInContactIsNot) {
  const BlockCell cell;
  CollisionWorld world(cell.setup.scene.model);
  // Solved from the top down, as in the descent above, so each path moves the hand straight up.
  const VecX high = cell.armAbove(0.45, VecX()), near = cell.armAbove(0.175, high), pressed = cell.armAbove(0.15, near);
  ASSERT_LT(cell.gapAt(world, pressed), 0.0) << "the fingertips are in the table";
  EXPECT_EQ(freeSpaceSteps(cell.setup, cell.home, cell.path({pressed, high}), kDt), 0);
  // From a few mm away and moving off, nothing can touch: all but the lead time is free.
  const JointTrajectory up = cell.path({near, high});
  const long path_steps = static_cast<long>(up.duration() / kDt);
  EXPECT_EQ(freeSpaceSteps(cell.setup, cell.home, up, kDt), path_steps - std::lround(FreeSpaceOptions{}.lead_time / kDt));
}

}  // namespace
}  // namespace graspsim
