// --resume never mixes trials stepped differently: manifest.json records the trials' physics step
// and solver iterations (grasp/campaign/result_store.h), and a directory whose finished trials
// were stepped otherwise is refused, naming both.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/common/error.h"
#include "grasp/campaign/campaign.h"
#include "grasp/campaign/result_store.h"
#include "grasp/results/result_json.h"
#include "grasp/trial/trial.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

class CampaignResumePhysics : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("graspsim_resume_physics_" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A manifest for two trials stepped at `dt` with `iterations`.
  static nlohmann::json manifest(double dt, int iterations) {
    CampaignConfig config;
    std::vector<PlannedTrial> trials = {{"a", TrialConfig{}}, {"b", TrialConfig{}}};
    for (PlannedTrial& t : trials) t.config.physics.dt = dt, t.config.physics.solver_iterations = iterations;
    return campaignManifest(config, trials);
  }
  // A first run of the campaign `m` that finished trial "a".
  void firstRun(const nlohmann::json& m) {
    ResultStore(dir_).begin(m, false);
    TrialResult r = resultIdentity(TrialConfig{});
    r.trial = "a";
    r.outcome = Outcome::Success;
    std::ofstream(fs::path(dir_) / "results.jsonl") << resultToJson(r).dump() << "\n";
  }
  nlohmann::json writtenManifest() const {
    std::ifstream in(fs::path(dir_) / "manifest.json");
    return nlohmann::json::parse(in);
  }
  // The InputError of resuming `dir_` with `m`, or "" when it resumes.
  std::string resumeError(const nlohmann::json& m) {
    try {
      ResultStore(dir_).begin(m, true);
      return "";
    } catch (const InputError& e) {
      return e.what();
    }
  }
  std::string dir_;
};

TEST_F(CampaignResumePhysics, TheManifestRecordsEachDistinctStep) {
  const nlohmann::json m = manifest(0.001, 50);
  ASSERT_EQ(m.at("trial_physics").size(), 1u);
  EXPECT_DOUBLE_EQ(m["trial_physics"][0].at("dt").get<double>(), 0.001);
  EXPECT_EQ(m["trial_physics"][0].at("solver_iterations").get<int>(), 50);
  EXPECT_DOUBLE_EQ(TrialConfig{}.physics.dt, kTrialDt) << "trials step at the trial step unless a campaign says otherwise";
}

TEST_F(CampaignResumePhysics, ResumingWithAnotherStepOrIterationCountIsRefused) {
  firstRun(manifest(0.001, 50));
  EXPECT_EQ(resumeError(manifest(0.001, 50)), "");
  const std::string dt = resumeError(manifest(0.0005, 50));
  EXPECT_NE(dt.find("manifest.json"), std::string::npos) << dt;
  EXPECT_NE(dt.find("its trials were stepped with [{\"dt\":0.001,\"solver_iterations\":50}]"), std::string::npos) << dt;
  EXPECT_NE(dt.find("this build steps them with [{\"dt\":0.0005,\"solver_iterations\":50}]; cannot resume"), std::string::npos) << dt;
  EXPECT_NE(resumeError(manifest(0.001, 25)).find("cannot resume"), std::string::npos);
}

TEST_F(CampaignResumePhysics, ADirectoryWithoutResultsResumesWithTheNewStep) {
  ResultStore(dir_).begin(manifest(0.001, 50), false);  // stopped before any trial finished
  EXPECT_EQ(resumeError(manifest(0.0005, 50)), "");
  EXPECT_DOUBLE_EQ(writtenManifest()["trial_physics"][0]["dt"].get<double>(), 0.0005);
}

TEST_F(CampaignResumePhysics, AManifestFromBeforeTheRecordResumesWithAWarning) {
  nlohmann::json old = manifest(0.001, 50);
  old.erase("trial_physics");
  firstRun(old);
  testing::internal::CaptureStderr();
  const std::string error = resumeError(manifest(0.001, 50));
  const std::string warning = testing::internal::GetCapturedStderr();
  EXPECT_EQ(error, "");
  EXPECT_NE(warning.find("does not record the trials' physics step"), std::string::npos) << warning;
  EXPECT_FALSE(writtenManifest().contains("trial_physics")) << "the finished trial's step is still unknown";
}

}  // namespace
}  // namespace graspsim
