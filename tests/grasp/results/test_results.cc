// The typed trial result: one writer and one reader that round-trip, the outcome table, the read
// policy of results.jsonl, and the one definition of the aggregates.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>
#include <set>

#include "core/common/error.h"
#include "grasp/results/result_json.h"
#include "grasp/results/result_statistics.h"
#include "grasp/results/results_file.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

TrialResult sample(const std::string& id, Outcome outcome, double f, double t, double eps) {
  TrialResult r;
  r.trial = id;
  r.object = "block";
  r.support = 1;
  r.case_id = 2;
  r.control.b2 = 1;
  r.engine = "ode";
  r.seed = 7;
  r.outcome = outcome;
  r.detail = "slip 1 mm, lifted 99 mm";
  r.f2d = 0.25;
  r.slip = 0.001;
  r.lift = 0.099;
  r.quality_before_lift = QualityRecord{true, eps * 1.1, f * 1.1, t * 1.1, 0.5, 12, ""};
  r.quality = QualityRecord{eps > 0, eps, f, t, 0.4, 9, eps > 0 ? "" : "no force closure"};
  r.instants = {3.0, 4.5, 7.5};
  r.simulated_time = 7.5;
  r.wall_seconds = 1.25;
  return r;
}

TEST(ResultJson, RoundTripsEveryField) {
  TrialResult r = sample("block_s1_c2_ode_seed7", Outcome::ObjectSlipped, 0.7, 0.9, 0.12);
  r.grip_friction = 0.0;
  const json written = resultToJson(r);
  const TrialResult back = resultFromJson(written, "test");
  EXPECT_EQ(resultToJson(back), written);
  EXPECT_EQ(back.outcome, Outcome::ObjectSlipped);
  ASSERT_TRUE(back.quality);
  EXPECT_DOUBLE_EQ(back.quality->t, 0.9);
  EXPECT_FALSE(back.friction);
  EXPECT_EQ(written["grip_friction"], 0.0);
  // The after-hold quality is repeated among the metrics for tables.
  EXPECT_EQ(written["metrics"]["epsilon"], 0.12);
  EXPECT_EQ(written["format_version"], kResultFormatVersion);
}

TEST(ResultJson, NoQualityIsNull) {
  TrialResult r = sample("x", Outcome::NoApproach, 0, 0, 0);
  r.quality.reset();
  r.quality_before_lift.reset();
  const json j = resultToJson(r);
  EXPECT_TRUE(j["quality"].is_null());
  EXPECT_FALSE(j["metrics"].contains("epsilon"));
  EXPECT_FALSE(resultFromJson(j, "test").quality);
}

TEST(Outcomes, OneTableBothWays) {
  std::set<std::string> names;
  for (Outcome o : allOutcomes()) {
    names.insert(outcomeName(o));
    EXPECT_EQ(parseOutcome(outcomeName(o)), o);
  }
  EXPECT_EQ(names.size(), allOutcomes().size());
  EXPECT_EQ(names.size(), 12u);  // lift_unreachable is the twelfth
  EXPECT_FALSE(parseOutcome("running"));
}

TEST(ResultJson, BadValuesNameTheField) {
  json j = resultToJson(sample("x", Outcome::Success, 1, 1, 0.1));
  auto message = [](const json& bad) {
    try {
      resultFromJson(bad, "results.jsonl:3");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  json a = j;
  a["outcome"] = "lifted";
  EXPECT_NE(message(a).find("results.jsonl:3"), std::string::npos);
  EXPECT_NE(message(a).find("'outcome'"), std::string::npos);
  json b = j;
  b["quality"]["epsilon"] = "big";
  EXPECT_NE(message(b).find("epsilon"), std::string::npos);
  json c = j;
  c["support"] = 0.5;
  EXPECT_NE(message(c).find("'support'"), std::string::npos);
  json d = j;
  d["format_version"] = kResultFormatVersion + 1;
  EXPECT_NE(message(d).find("newer"), std::string::npos);
  json e = j;
  e.erase("trial");
  EXPECT_NE(message(e).find("'trial'"), std::string::npos);
}

TEST(ResultJson, ReadsLinesOfEarlierVersions) {
  // A crashed-trial line as version 0 wrote it: identity, outcome and detail only.
  const json old = {{"trial", "t1"}, {"object", "mug"}, {"support", 0}, {"case", 1}, {"engine", "bullet"},
                    {"seed", 1}, {"outcome", "crashed"}, {"detail", "boom"}};
  const TrialResult r = resultFromJson(old, "old");
  EXPECT_EQ(r.outcome, Outcome::Crashed);
  EXPECT_EQ(r.instants.first_touch, -1);
  EXPECT_FALSE(r.quality);
}

TEST(ResultJson, PlacementRoundTripsAndOldLinesMeanTheCentre) {
  TrialResult r = sample("block_s1_c2_p3_ode_seed7", Outcome::Success, 0.7, 0.9, 0.12);
  r.placement = {0.0731, -0.1152, 2.25, 3};
  const json written = resultToJson(r);
  EXPECT_EQ(written["placement"], json({{"x", 0.0731}, {"y", -0.1152}, {"yaw", 2.25}, {"index", 3}}));
  const TrialResult back = resultFromJson(written, "test");
  EXPECT_EQ(back.placement.x, 0.0731);
  EXPECT_EQ(back.placement.y, -0.1152);
  EXPECT_EQ(back.placement.yaw, 2.25);
  EXPECT_EQ(back.placement.index, 3);
  json old = written;
  old.erase("placement");  // a line from before placements
  const TrialResult centred = resultFromJson(old, "old");
  EXPECT_EQ(centred.placement.x, 0.0);
  EXPECT_EQ(centred.placement.y, 0.0);
  EXPECT_EQ(centred.placement.yaw, 0.0);
  EXPECT_EQ(centred.placement.index, 0);
  json bad = written;
  bad["placement"]["index"] = "first";
  EXPECT_THROW(resultFromJson(bad, "bad"), InputError);
}

TEST(ResultStatistics, DefinitionsOverTheSuccesses) {
  const std::vector<TrialResult> rows = {sample("a", Outcome::Success, 0.5, 1.0, 0.2),
                                         sample("b", Outcome::Success, 1.0, 0.5, 0.1),
                                         sample("c", Outcome::ObjectDropped, 9.0, 9.0, 0.9)};
  const ResultStatistics s = summarizeResults(rows);
  EXPECT_EQ(s.trials, 3);
  EXPECT_EQ(s.successes, 2);
  // QF = sqrt(mean f^-2) over the two successes: sqrt((4 + 1) / 2).
  EXPECT_NEAR(s.qf, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(s.qt, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(s.mean_epsilon, 0.15, 1e-12);  // the dropped trial's 0.9 does not count
  EXPECT_EQ(s.outcomes.at("success"), 2);
  EXPECT_EQ(s.outcomes.at("object_dropped"), 1);
  EXPECT_NEAR(s.successRate(), 2.0 / 3.0, 1e-12);
}

TEST(ResultStatistics, EndOfClosingQualityOverTheSameSuccesses) {
  // sample() gives f, t, epsilon 1.1 times larger at the end of closing than after the hold.
  std::vector<TrialResult> rows = {sample("a", Outcome::Success, 0.5, 1.0, 0.2), sample("b", Outcome::Success, 1.0, 0.5, 0.1),
                                   sample("c", Outcome::ObjectDropped, 9.0, 9.0, 0.9),
                                   sample("d", Outcome::Success, 2.0, 2.0, 0.3)};
  rows[3].quality_before_lift.reset();  // a success without a closing quality counts only after the hold
  const ResultStatistics s = summarizeResults(rows);
  EXPECT_NEAR(s.at_closing.qf, std::sqrt((1 / (0.55 * 0.55) + 1 / (1.1 * 1.1)) / 2), 1e-12);
  EXPECT_NEAR(s.at_closing.qt, std::sqrt((1 / (1.1 * 1.1) + 1 / (0.55 * 0.55)) / 2), 1e-12);
  EXPECT_NEAR(s.at_closing.mean_epsilon, (0.22 + 0.11) / 2, 1e-12);
  EXPECT_NEAR(s.afterHold().mean_epsilon, (0.2 + 0.1 + 0.3) / 3, 1e-12);
  EXPECT_NEAR(s.afterHold().qf, std::sqrt((4.0 + 1.0 + 0.25) / 3), 1e-12);
}

TEST(ResultStatistics, ZeroFMakesQfInfiniteAndIsCounted) {
  const ResultStatistics s = summarizeResults({sample("a", Outcome::Success, 0.0, 1.0, 0.0)});
  EXPECT_TRUE(std::isinf(s.qf));
  EXPECT_EQ(s.f_zero, 1);
  EXPECT_TRUE(std::isnan(summarizeResults(std::vector<TrialResult>{}).qf));
}

TEST(ResultStatistics, BitIdenticalInAnyOrder) {
  std::vector<TrialResult> rows;
  for (int i = 0; i < 20; ++i)
    rows.push_back(sample("t" + std::to_string(i), Outcome::Success, 0.1 + 0.37 * i, 0.3 + 0.11 * i, 0.01 * i + 1e-3));
  const ResultStatistics a = summarizeResults(rows);
  std::reverse(rows.begin(), rows.end());
  std::swap(rows[3], rows[11]);
  const ResultStatistics b = summarizeResults(rows);
  EXPECT_EQ(a.qf, b.qf);
  EXPECT_EQ(a.qt, b.qt);
  EXPECT_EQ(a.mean_epsilon, b.mean_epsilon);
}

TEST(ResultsFile, TornLastLineSkippedBadLineNamed) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_results_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string line = resultToJson(sample("a", Outcome::Success, 1, 1, 0.1)).dump();
  std::ofstream(dir / "results.jsonl") << line << "\n" << line.substr(0, 40);
  const ResultsFile f = readCampaignResults(dir.string());
  EXPECT_EQ(f.results.size(), 1u);
  EXPECT_FALSE(f.torn_last_line.empty());
  std::ofstream(dir / "results.jsonl") << line << "\n{\"trial\": \"b\", \"outcome\": \"flew\"}\n" << line << "\n";
  try {
    readCampaignResults(dir.string());
    FAIL() << "an unknown outcome on line 2 must be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results.jsonl:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspsim
