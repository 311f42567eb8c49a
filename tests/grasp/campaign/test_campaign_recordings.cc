// `recordings: false` (docs/campaign-format.md): a campaign writes no recording.gsrec, its results
// are those of the same campaign with recordings, and its reports are still made, pixel for pixel
// the same, from the recording the trial keeps in memory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "core/common/error.h"
#include "grasp/campaign/campaign.h"
#include "grasp/results/result_json.h"
#include "grasp/results/results_file.h"
#include "render/png_io.h"

namespace graspsim {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

struct CampaignRun {
  std::map<std::string, json> results;  // by trial id, wall-clock fields taken out
  std::map<std::string, render::ImageRGB8> reports;
  std::map<std::string, bool> has_recording;  // trials/<id>/recording.gsrec exists
  bool recordings_folder_empty = false;
  json manifest_campaign;
};

// Runs into `dir` and reads what it wrote; both runs use the same directory, which the reports'
// headers name.
CampaignRun runBlockCampaign(bool recordings, const fs::path& dir) {
  fs::remove_all(dir);
  json j = {{"objects", {"block"}}, {"supports", {0}}, {"cases", {1, 2}}, {"engine", "ode"}, {"reports", true}};
  if (!recordings) j["recordings"] = false;
  CampaignOptions options;
  options.jobs = 2;
  options.progress = false;
  runCampaign(campaignFromJson(j, "test"), GRASPSIM_ASSET_DIR, dir.string(), options);
  CampaignRun run;
  for (const TrialResult& r : readCampaignResults(dir.string()).results) {
    run.results[r.trial] = resultToJsonWithoutWallClock(r);
    run.reports[r.trial] = render::readPng((dir / "reports" / (r.trial + ".png")).string());
    run.has_recording[r.trial] = fs::exists(dir / "trials" / r.trial / "recording.gsrec");
  }
  run.recordings_folder_empty = fs::is_empty(dir / "recordings");
  std::ifstream in(dir / "manifest.json");
  run.manifest_campaign = json::parse(in).at("campaign");
  fs::remove_all(dir);
  return run;
}

TEST(CampaignRecordings, OffWritesNoRecordingButTheSameResultsAndReports) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_recordings_" + std::to_string(::getpid()));
  const CampaignRun a = runBlockCampaign(true, dir), b = runBlockCampaign(false, dir);

  ASSERT_EQ(a.results.size(), 2u);
  EXPECT_EQ(a.results, b.results) << "a recording is an output, never an input of the trial";
  EXPECT_FALSE(a.manifest_campaign.contains("recordings")) << "the default leaves older manifests as they were";
  EXPECT_EQ(b.manifest_campaign.value("recordings", true), false) << "workers and --resume read the switch here";
  EXPECT_FALSE(a.recordings_folder_empty);
  EXPECT_TRUE(b.recordings_folder_empty);
  for (const auto& [id, result] : a.results) {
    EXPECT_TRUE(a.has_recording.at(id)) << id;
    EXPECT_FALSE(b.has_recording.at(id)) << id;
    const render::ImageRGB8 &ra = a.reports.at(id), &rb = b.reports.at(id);
    EXPECT_TRUE(ra.width == rb.width && ra.height == rb.height && ra.data == rb.data)
        << id << ": the report without a file is made from the same recording, kept in memory";
  }
}

TEST(CampaignRecordings, SwitchMustBeABoolean) {
  json j = {{"objects", {"block"}}, {"recordings", "no"}};
  try {
    campaignFromJson(j, "camp.json");
    FAIL() << "a string was taken for the recordings switch";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("recordings"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspsim
