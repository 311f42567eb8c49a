// Replaying a recorded trial into its grasp controller reproduces the recorded commands bit for
// bit (the controller is deterministic and the control stream stores exactly what it read), and a
// controller with a perturbed parameter does not: the replay reports the mismatch, so the check
// can fail. One case-2 trial (eq. 5 on the tactile pads) of the block on ODE, run once.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "core/common/error.h"
#include "grasp/results/outcome.h"
#include "grasp/trial/trial.h"
#include "grasp/trial/trial_replay.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

class TrialReplayTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string((fs::temp_directory_path() / ("graspsim_replay_" + std::to_string(::getpid()))).string());
    TrialConfig c;
    c.object.name = "block";
    c.case_id = 2;
    c.engine = "ode";
    c.write_report = false;
    result_ = new TrialResult(runTrial(c, GRASPSIM_ASSET_DIR, *dir_));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete result_;
  }
  static std::string* dir_;
  static TrialResult* result_;
};
std::string* TrialReplayTest::dir_ = nullptr;
TrialResult* TrialReplayTest::result_ = nullptr;

TEST_F(TrialReplayTest, ReplayReproducesTheRecordedCommandsExactly) {
  ASSERT_EQ(result_->outcome, Outcome::Success) << result_->detail;
  TrialReplayOptions exact;
  exact.tolerance = 0;
  const TrialReplay replay = replayTrial(*dir_, exact);
  const ReplayReport& r = replay.report;
  // Close, lift (2 s) and hold (1 s) at the 1 ms control period: thousands of updates, 6 finger joints + knuckle.
  EXPECT_GT(r.steps.size(), 3000u);
  EXPECT_EQ(r.joints.size(), 7u);
  EXPECT_EQ(r.max_deviation, 0.0);
  EXPECT_EQ(r.mismatches, 0u);
  EXPECT_TRUE(r.agrees());
  // The case-2 controller got to eq. 5 on the recorded pads, and finished as in the trial: its
  // finger joints came to rest (JointRest) well before the 4 s timeout.
  bool controlled = false;
  for (const ReplayStep& s : r.steps) controlled = controlled || s.phase == GraspPhase::Controlling;
  EXPECT_TRUE(controlled);
  EXPECT_EQ(r.steps.back().phase, GraspPhase::Done) << graspPhaseName(r.steps.back().phase);
}

TEST_F(TrialReplayTest, AFasterClosingSpeedIsAMismatchFromTheFirstUpdates) {
  TrialReplayOptions faster;
  faster.set = {{"closing_speed", 0.55}};
  const ReplayReport r = replayTrial(*dir_, faster).report;
  EXPECT_FALSE(r.agrees());
  // 0.05 rad/s more for one 1 ms period already: 5e-5 rad on the first update.
  ASSERT_FALSE(r.steps.empty());
  EXPECT_NEAR(r.steps.front().deviation, 0.05 * 0.001, 1e-9);
  EXPECT_GT(r.max_deviation, 1e-3);
}

TEST_F(TrialReplayTest, ATactileParameterIsAMismatchOnlyOnceEq5Runs) {
  // The gradient step only acts on the pads' data (Controlling); the closing before it agrees.
  TrialReplayOptions bigger_step;
  bigger_step.set = {{"step_size", 0.04}};
  const ReplayReport r = replayTrial(*dir_, bigger_step).report;
  ASSERT_FALSE(r.agrees());
  const ReplayStep& first_bad = *std::find_if(r.steps.begin(), r.steps.end(), [&](const ReplayStep& s) { return s.deviation > 0; });
  EXPECT_EQ(first_bad.phase, GraspPhase::Controlling);
  EXPECT_EQ(r.steps.front().deviation, 0.0);
}

TEST_F(TrialReplayTest, AnUnknownParameterOrDirectoryIsNamed) {
  TrialReplayOptions bad;
  bad.set = {{"closing_sped", 1.0}};
  EXPECT_THROW(replayTrial(*dir_, bad), InputError);
  EXPECT_THROW(replayTrial(*dir_ + "/nope"), InputError);
}

}  // namespace
}  // namespace graspsim
