// Engines side by side (docs/engine-comparison.md): `engines` in campaign files, every trial
// planned on each engine, and the agreement measures computed from the typed results.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/error.h"
#include "grasp/campaign/campaign.h"
#include "tests/grasp/campaign/campaign_file_errors.h"
#include "grasp/campaign/engine_comparison.h"
#include "grasp/campaign/summary_tables.h"

namespace graspsim {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

TEST(EngineComparison, EnginesAreReadCheckedAndWrittenBack) {
  const CampaignConfig both = campaignFromJson(json{{"engines", {"ode", "bullet"}}}, "t");
  EXPECT_EQ(both.engines, (std::vector<std::string>{"ode", "bullet"}));
  EXPECT_EQ(enginesLabel(both), "ode+bullet");
  EXPECT_EQ(campaignToJson(both)["engines"], json({"ode", "bullet"}));
  EXPECT_FALSE(campaignToJson(both).contains("engine"));
  EXPECT_EQ(campaignFromJson(campaignToJson(both), "again").engines, both.engines);

  const CampaignConfig one = campaignFromJson(json{{"engine", "ode"}}, "t");
  EXPECT_EQ(campaignToJson(one)["engine"], "ode");  // as manifests were before, so --resume matches
  EXPECT_FALSE(campaignToJson(one).contains("engines"));

  EXPECT_NE(campaignErrorOf({{"engine", "ode"}, {"engines", {"ode"}}}).find("not both"), std::string::npos);
  EXPECT_NE(campaignErrorOf({{"engines", json::array()}}).find("at least one"), std::string::npos);
  EXPECT_NE(campaignErrorOf({{"engines", {"ode", "bullet", "ode"}}}).find("'ode' twice"), std::string::npos);
}

TEST(EngineComparison, EveryTrialIsPlannedOnEachEngineNextToEachOther) {
  CampaignConfig c = campaignFromJson(json{{"objects", {"block"}}, {"supports", {0}}, {"cases", {1, 2}}, {"engines", {"ode", "bullet"}}}, "t");
  const auto trials = planTrials(c, GRASPSIM_ASSET_DIR);
  ASSERT_EQ(trials.size(), 4u);
  EXPECT_EQ(trials[0].id, "block_s0_c1_ode_seed1");
  EXPECT_EQ(trials[1].id, "block_s0_c1_bullet_seed1");
  EXPECT_EQ(trials[3].id, "block_s0_c2_bullet_seed1");
  // Everything but the engine is the same trial.
  const TrialConfig &a = trials[0].config, &b = trials[1].config;
  EXPECT_EQ(a.engine, "ode");
  EXPECT_EQ(b.engine, "bullet");
  EXPECT_EQ(a.object.name, b.object.name);
  EXPECT_EQ(a.support, b.support);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.case_id, b.case_id);

  c.engines = {"ode", "no_such_engine"};
  EXPECT_THROW(planTrials(c, GRASPSIM_ASSET_DIR), InputError);
}

TrialResult run(const std::string& object, int case_id, const std::string& engine, Outcome outcome, double epsilon,
                double lift) {
  TrialResult r;
  r.object = object;
  r.case_id = case_id;
  r.engine = engine;
  r.seed = 1;
  r.trial = object + "_s0_c" + std::to_string(case_id) + "_" + engine + "_seed1";
  r.outcome = outcome;
  r.lift = lift;
  if (outcome == Outcome::Success) r.quality = QualityRecord{true, epsilon, 2 * epsilon, 3 * epsilon, 0.01, 6, ""};
  return r;
}

TEST(EngineComparison, AgreementAndDifferencesArePerPairOverTheTrialsBothRan) {
  const std::vector<TrialResult> results = {
      run("mug", 1, "ode", Outcome::Success, 0.10, 0.100), run("mug", 1, "bullet", Outcome::Success, 0.16, 0.096),
      run("ball", 1, "ode", Outcome::Success, 0.20, 0.100), run("ball", 1, "bullet", Outcome::ObjectMissed, 0, 0.0),
      run("cup", 2, "ode", Outcome::ObjectSlipped, 0, 0.020), run("cup", 2, "bullet", Outcome::ObjectMissed, 0, 0.0),
      run("block", 1, "ode", Outcome::Success, 0.30, 0.100)};  // not run on bullet
  const EngineComparison c = compareEngines(results);
  ASSERT_EQ(c.engines, (std::vector<std::string>{"bullet", "ode"}));
  ASSERT_EQ(c.pairs.size(), 1u);
  const EnginePairAgreement& p = c.pairs[0];
  EXPECT_EQ(p.a, "bullet");
  EXPECT_EQ(p.trials, 3);         // block ran on ode only
  EXPECT_EQ(p.same_success, 2);   // mug (both), cup (neither)
  EXPECT_EQ(p.same_outcome, 1);   // mug; cup slipped on one, was missed on the other
  EXPECT_NEAR(p.successAgreement(), 2.0 / 3, 1e-15);
  ASSERT_EQ(p.epsilon.count, 1);  // only the mug was grasped on both
  EXPECT_NEAR(p.epsilon.mean(), 0.06, 1e-12);
  EXPECT_NEAR(p.f.mean(), 0.12, 1e-12);
  EXPECT_NEAR(p.t.mean(), 0.18, 1e-12);
  EXPECT_EQ(p.lift.count, 3);
  EXPECT_NEAR(p.lift.mean(), (0.004 + 0.1 + 0.02) / 3, 1e-12);

  const auto disagree = c.disagreements();
  ASSERT_EQ(disagree.size(), 1u);
  EXPECT_EQ(disagree[0]->label, "ball_s0_c1_seed1");
  EXPECT_EQ(disagree[0]->runs.at("bullet")->outcome, Outcome::ObjectMissed);
  EXPECT_EQ(c.per_engine.at("ode").at(1).successes, 3);
  EXPECT_EQ(c.per_engine.at("bullet").at(1).successes, 1);

  EXPECT_TRUE(compareEngines({results[0], results[2]}).engines.empty()) << "one engine: nothing to compare";
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(EngineComparison, SummariesShowThePairsAndLinkTheDisagreementsReports) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_engines_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const SummaryTables t = buildSummaryTables({run("mug", 1, "ode", Outcome::Success, 0.1, 0.1),
                                              run("mug", 1, "mujoco", Outcome::ObjectDropped, 0, 0.03)});
  writeSummaryJson(t, dir.string());
  writeSummaryMarkdown(t, dir.string());
  writeGalleryHtml(t, dir.string());
  const json s = json::parse(readFile(dir / "summary.json"));
  ASSERT_TRUE(s.contains("engines"));
  EXPECT_EQ(s["engines"]["pairs"][0]["trials"], 1);
  EXPECT_EQ(s["engines"]["pairs"][0]["same_success"], 0);
  EXPECT_EQ(s["engines"]["disagreements"][0]["runs"]["mujoco"]["outcome"], "object_dropped");
  EXPECT_EQ(s["objects"].size(), 2u) << "one row per engine";
  const std::string md = readFile(dir / "summary.md");
  EXPECT_NE(md.find("## Engines side by side"), std::string::npos);
  EXPECT_NE(md.find("[object_dropped](reports/mug_s0_c1_mujoco_seed1.png)"), std::string::npos);
  EXPECT_NE(readFile(dir / "index.html").find("reports/mug_s0_c1_ode_seed1.png"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace graspsim
