// Case 1 of the method uses no tactile data at all ("continue the approach motion after the
// touch"): its controller is never handed the tactile arrays. Checked by running the hand of the
// robot cell on ODE with a tactile source that counts every read, and one that returns garbage:
// case 1 reads nothing and commands the same references bit for bit; case 2 (eq. 5, b2 = 1) does
// read the pads, so the counting source would catch a case-1 read.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/io/scene_xml.h"
#include "core/sim/stepping_loop.h"
#include "grasp/control/grasp_controller.h"
#include "grasp/control/sim_robot.h"
#include "grasp/trial/trial_config.h"

namespace graspsim {
namespace {

// Passes the real readings on and counts the calls.
class CountingReadings : public TactileInterface {
 public:
  explicit CountingReadings(const TactileInterface& real) : real_(real) {}
  const TactileFrame* frame(int sensor) const override {
    ++reads;
    return real_.frame(sensor);
  }
  mutable int reads = 0;

 private:
  const TactileInterface& real_;
};

// Every pad pressed hard, at a NaN centroid: any controller that used it would show it.
class GarbageReadings : public TactileInterface {
 public:
  GarbageReadings() {
    frame_.total_force = 1e6;
    frame_.centroid_W = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    frame_.normal_W = Vec3(0.3, -0.9, 0.3).normalized();
  }
  const TactileFrame* frame(int) const override { return &frame_; }

 private:
  TactileFrame frame_;
};

struct ClosingRun {
  std::vector<double> references;  // every finger joint's reference after every control period
  GraspPhase end = GraspPhase::Closing;
};

// The hand of the robot cell (arm at its zero pose, nothing to grasp) closing under the case's
// controller for `seconds` on ODE; `readings` null: the trial's own (the tactile system's).
ClosingRun closeHand(int case_id, const TactileInterface* readings, double seconds = 1.5) {
  SceneModelPtr model = loadScene(std::string(GRASPSIM_ASSET_DIR) + "/scenes/robot_cell.xml");
  const HandModel hand(model);
  PhysicsConfig physics;
  physics.engine = "ode";
  Simulator sim(model, physics, makeInitialState(*model));
  TactileSystem tactile(*model);
  const SimTactile real(*model, tactile);
  constexpr double kPeriod = 0.001;
  PdController pd = PdController::forDevice(*model, hand.device(), PdGains{}, kPeriod);
  pd.holdCurrent(sim.state());
  SteppingLoop loop(sim, pd, &tactile, LoopTiming{kPeriod, 0});
  const std::unique_ptr<GraspController> controller = makeGraspController(hand, readings ? *readings : real, controlCase(case_id));
  SimHand hand_io(sim, pd);
  controller->start(hand_io);
  ClosingRun run;
  loop.run(seconds, [&](double) {
    controller->update(hand_io, loop.controlPeriod());
    for (int i = 0; i < hand.numFingers(); ++i)
      for (int joint : {hand.proximalJoint(i), hand.distalJoint(i)}) run.references.push_back(pd.reference(joint));
  });
  run.end = controller->phase();
  return run;
}

TEST(GraspController, CaseOneNeverReadsTactileData) {
  SceneModelPtr model = loadScene(std::string(GRASPSIM_ASSET_DIR) + "/scenes/robot_cell.xml");
  const TactileSystem tactile(*model);
  const SimTactile real(*model, tactile);
  const CountingReadings counting(real);
  const ClosingRun run = closeHand(1, &counting);
  EXPECT_EQ(counting.reads, 0);
  // With nothing to grasp the fingers keep closing: finger 0's proximal reference advanced at the
  // closing speed (0.5 rad/s for 1.5 s), the closing is not over.
  const size_t per_period = 6, last = run.references.size() - per_period;
  EXPECT_NEAR(run.references[last] - run.references[0], 0.5 * 1.5, 0.05);
  EXPECT_EQ(run.end, GraspPhase::Closing);
}

TEST(GraspController, CaseOneCommandsDoNotDependOnTactileData) {
  const GarbageReadings garbage;
  const ClosingRun with_garbage = closeHand(1, &garbage);
  const ClosingRun with_real = closeHand(1, nullptr);
  ASSERT_FALSE(with_real.references.empty());
  EXPECT_EQ(with_garbage.references, with_real.references);  // bit for bit
}

TEST(GraspController, CaseTwoReadsThePadsSoTheCountingSourceWouldSeeACaseOneRead) {
  SceneModelPtr model = loadScene(std::string(GRASPSIM_ASSET_DIR) + "/scenes/robot_cell.xml");
  const TactileSystem tactile(*model);
  const SimTactile real(*model, tactile);
  const CountingReadings counting(real);
  closeHand(2, &counting, 0.2);
  EXPECT_GT(counting.reads, 0);
  // And what it reads changes what it commands.
  const GarbageReadings garbage;
  EXPECT_NE(closeHand(2, &garbage, 0.2).references, closeHand(2, nullptr, 0.2).references);
}

}  // namespace
}  // namespace graspsim
