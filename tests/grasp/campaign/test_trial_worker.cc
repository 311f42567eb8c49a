// A campaign thread's worker process runs one trial after another (grasp/campaign/trial_worker.h):
// the trials it runs give the results a fresh process gives, and a worker that crashed is replaced
// by a fresh one for the next attempt.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "grasp/campaign/campaign.h"
#include "grasp/campaign/trial_worker.h"
#include "grasp/results/result_json.h"
#include "grasp/results/results_file.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

class TrialWorkerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("graspsim_trial_worker_" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
    // A campaign of two quick trials (the block, cases 1 and 2, no reports) makes the directory
    // and manifest.json; the reference results are then each trial's in a process of its own.
    const CampaignConfig config = campaignFromJson(
        json{{"objects", {"block"}}, {"supports", {0}}, {"cases", {1, 2}}, {"engine", "ode"}, {"reports", false}}, "test");
    CampaignOptions options;
    options.jobs = 1;
    options.progress = false;
    runCampaign(config, GRASPSIM_ASSET_DIR, dir_, options);
    for (const char* id : {"block_s0_c1_ode_seed1", "block_s0_c2_ode_seed1"}) {
      TrialWorker fresh(dir_, GRASPSIM_ASSET_DIR);
      const WorkerEnd end = runIn(fresh, id);
      ASSERT_EQ(end.how, WorkerEnd::How::Result) << id << ": " << end.message;
      fresh_[id] = resultToJsonWithoutWallClock(end.result);
    }
    // The campaign ran both in one worker process: the same results.
    for (const TrialResult& r : readCampaignResults(dir_).results) EXPECT_EQ(resultToJsonWithoutWallClock(r), fresh_.at(r.trial));
  }
  void TearDown() override {
    ::unsetenv("GRASPSIM_TEST_CRASH_TRIAL");
    ::unsetenv("GRASPSIM_TEST_HANG_TRIAL");
    fs::remove_all(dir_);
  }
  WorkerEnd runIn(TrialWorker& worker, const std::string& id, int attempt = 1, double timeout = 120) {
    fs::remove_all(fs::path(dir_) / "trials" / id);
    fs::create_directories(fs::path(dir_) / "trials" / id);
    return worker.run(WorkerJob{id, attempt, timeout, false}, nullptr);
  }
  std::string dir_;
  std::map<std::string, json> fresh_;
};

TEST_F(TrialWorkerTest, OneProcessRunsTrialAfterTrialWithTheSameResults) {
  TrialWorker worker(dir_, GRASPSIM_ASSET_DIR);
  // Each trial twice, interleaved: what a process ran before changes nothing. The two cases share
  // their approach (shared_approach.h): only the first trial perceives and plans.
  int k = 0;
  for (const char* id : {"block_s0_c1_ode_seed1", "block_s0_c2_ode_seed1", "block_s0_c1_ode_seed1", "block_s0_c2_ode_seed1"}) {
    const WorkerEnd end = runIn(worker, id);
    ASSERT_EQ(end.how, WorkerEnd::How::Result) << id << ": " << end.message;
    EXPECT_EQ(resultToJsonWithoutWallClock(end.result), fresh_.at(id)) << id;
    EXPECT_EQ(end.result.phase_seconds.perceive == 0.0, k++ > 0) << id;
  }
  EXPECT_EQ(worker.processesStarted(), 1);
}

TEST_F(TrialWorkerTest, ACrashedWorkerIsReplacedForTheNextAttempt) {
  TrialWorker worker(dir_, GRASPSIM_ASSET_DIR);
  ASSERT_EQ(runIn(worker, "block_s0_c1_ode_seed1").how, WorkerEnd::How::Result);
  ::setenv("GRASPSIM_TEST_CRASH_TRIAL", "block_s0_c2_ode_seed1@1", 1);  // for worker processes started from now
  TrialWorker crashing(dir_, GRASPSIM_ASSET_DIR);
  const WorkerEnd crashed = runIn(crashing, "block_s0_c2_ode_seed1", 1);
  EXPECT_EQ(crashed.how, WorkerEnd::How::Crashed);
  EXPECT_NE(crashed.message.find("SIGSEGV"), std::string::npos) << crashed.message;
  const WorkerEnd retried = runIn(crashing, "block_s0_c2_ode_seed1", 2);
  ASSERT_EQ(retried.how, WorkerEnd::How::Result) << retried.message;
  EXPECT_EQ(resultToJsonWithoutWallClock(retried.result), fresh_.at("block_s0_c2_ode_seed1"));
  EXPECT_EQ(crashing.processesStarted(), 2) << "the retry runs in a fresh process";
  // The first worker, started before the hook was set, goes on.
  EXPECT_EQ(runIn(worker, "block_s0_c2_ode_seed1").how, WorkerEnd::How::Result);
  EXPECT_EQ(worker.processesStarted(), 1);
}

// (The hooks below are read by worker processes when they start: each test sets them, with the
// campaign's threads long joined, before the TrialWorker that should see them starts its process.)

TEST_F(TrialWorkerTest, ACrashInAReusedWorkerSaysSoAndTheNextAttemptGetsAFreshOne) {
  ::setenv("GRASPSIM_TEST_CRASH_TRIAL", "block_s0_c2_ode_seed1@1", 1);
  TrialWorker worker(dir_, GRASPSIM_ASSET_DIR);
  ASSERT_EQ(runIn(worker, "block_s0_c1_ode_seed1").how, WorkerEnd::How::Result);
  const WorkerEnd in_reused = runIn(worker, "block_s0_c2_ode_seed1", 1);
  EXPECT_EQ(in_reused.how, WorkerEnd::How::Crashed);
  EXPECT_TRUE(in_reused.reused_process) << "the campaign runs this attempt again";
  const WorkerEnd in_fresh = runIn(worker, "block_s0_c2_ode_seed1", 1);  // as the campaign does
  EXPECT_EQ(in_fresh.how, WorkerEnd::How::Crashed);
  EXPECT_FALSE(in_fresh.reused_process) << "a crash in a fresh process is the trial's";
  ASSERT_EQ(runIn(worker, "block_s0_c2_ode_seed1", 2).how, WorkerEnd::How::Result);
  EXPECT_EQ(worker.processesStarted(), 3);
}

TEST_F(TrialWorkerTest, TheWatchdogStopsAWorkerAndTheNextTrialGetsAFreshOne) {
  ::setenv("GRASPSIM_TEST_HANG_TRIAL", "block_s0_c1_ode_seed1", 1);
  TrialWorker worker(dir_, GRASPSIM_ASSET_DIR);
  const WorkerEnd hung = runIn(worker, "block_s0_c1_ode_seed1", 1, 1.0);
  EXPECT_EQ(hung.how, WorkerEnd::How::TimedOut);
  const WorkerEnd next = runIn(worker, "block_s0_c2_ode_seed1");
  ASSERT_EQ(next.how, WorkerEnd::How::Result) << next.message;
  EXPECT_EQ(resultToJsonWithoutWallClock(next.result), fresh_.at("block_s0_c2_ode_seed1"));
  EXPECT_EQ(worker.processesStarted(), 2);
}

TEST_F(TrialWorkerTest, AWorkerIsReplacedAfterItsShareOfTrials) {
  TrialWorker worker(dir_, GRASPSIM_ASSET_DIR, 2);
  for (const char* id : {"block_s0_c1_ode_seed1", "block_s0_c2_ode_seed1", "block_s0_c1_ode_seed1"})
    ASSERT_EQ(runIn(worker, id).how, WorkerEnd::How::Result) << id;
  EXPECT_EQ(worker.processesStarted(), 2);
}

}  // namespace
}  // namespace graspsim
