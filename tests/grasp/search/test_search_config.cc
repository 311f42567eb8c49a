// Campaign and search files: defaults, YAML = JSON, and every bad field named.
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/io/config_file.h"
#include "grasp/campaign/campaign.h"
#include "grasp/control/control_json.h"
#include "grasp/planning/plan_json.h"
#include "grasp/search/parameter_search.h"

namespace graspsim {
namespace {

using json = nlohmann::json;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CampaignFile, BundledCampaignsLoad) {
  const CampaignConfig d = loadCampaign(std::string(GRASPSIM_ASSET_DIR) + "/campaigns/default.json");
  EXPECT_EQ(d.cases, (std::vector<int>{1, 2}));
  const CampaignConfig q = loadCampaign(std::string(GRASPSIM_ASSET_DIR) + "/campaigns/quick.yaml");
  EXPECT_EQ(q.name, "quick");
  EXPECT_EQ(q.cases, (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(q.control["b2"], 1.0);
  // Round trip through the manifest form.
  EXPECT_EQ(campaignToJson(campaignFromJson(campaignToJson(q), "round trip")), campaignToJson(q));
}

TEST(CampaignFile, ControlOverridesReachEveryTrialAndCasesKeepTheirWeights) {
  CampaignConfig c = campaignFromJson(json{{"objects", {"block"}}, {"supports", {0}}, {"cases", {1, 2, 0}},
                                           {"control", {{"b3", 0.25}, {"grip_effort", 0.6}}}},
                                      "test");
  const auto trials = planTrials(c, GRASPSIM_ASSET_DIR);
  ASSERT_EQ(trials.size(), 3u);
  for (const auto& t : trials) {
    EXPECT_EQ(t.config.control.grip_effort, 0.6);
    if (t.config.case_id == 2) {
      EXPECT_EQ(t.config.control.b2, 1.0);
    }
    EXPECT_EQ(t.config.control.b3, t.config.case_id == 0 ? 0.25 : 0.0) << t.id;
  }
}

TEST(CampaignFile, BadFieldsAreNamed) {
  auto err = [](json j) { return errorOf([&] { campaignFromJson(j, "c.yaml"); }); };
  EXPECT_NE(err({{"control", {{"b1", 1.0}}}}).find("control.b1"), std::string::npos);  // weights need case 0
  EXPECT_NE(err({{"control", {{"grip", 1.0}}}}).find("unknown control parameter 'grip'"), std::string::npos);
  EXPECT_NE(err({{"control", {{"grip_effort", "high"}}}}).find("control.grip_effort"), std::string::npos);
  EXPECT_NE(err({{"control", {{"grip_effort", -1.0}}}}).find("grip_effort"), std::string::npos);
  EXPECT_NE(err({{"cases", {3}}}).find("cases"), std::string::npos);
  EXPECT_NE(err({{"engine", 5}}).find("engine: expected a string"), std::string::npos);
  EXPECT_NE(err({{"reports", "yes"}}).find("reports"), std::string::npos);
  EXPECT_NE(err({{"trail", json::object()}}).find("unknown field 'trail'"), std::string::npos);
  EXPECT_NE(err({{"supports", json::array()}}).find("must not be empty"), std::string::npos);
  EXPECT_NE(err({{"cases", {0}}, {"control", {{"b1", ".nan"}}}}).find("control.b1: expected a number"), std::string::npos);
  // Numbers are checked, not converted.
  EXPECT_NE(err({{"cases", {0.5}}}).find("cases[0]: expected a whole number"), std::string::npos);
  EXPECT_NE(err({{"supports", {true}}}).find("supports[0]"), std::string::npos);
  EXPECT_NE(err({{"seeds", {-1}}}).find("seeds[0]: expected a whole number >= 0"), std::string::npos);
  EXPECT_NE(err({{"supports", {1LL << 40}}}).find("supports[0]"), std::string::npos);
  EXPECT_NE(err({{"objects", {1}}}).find("objects[0]: expected a string"), std::string::npos);
}

TEST(ControlJson, RoundTripsEveryField) {
  TactileControlParams p;
  double v = 0.125;
  for (const auto& name : controlParamNames()) controlParam(p, name, "test") = (v += 0.0625);
  TactileControlParams q;
  controlParamsFromJson(controlParamsToJson(p), q, "test");
  EXPECT_EQ(controlParamsToJson(q), controlParamsToJson(p));
}

TEST(SearchFile, DefaultsAndExampleLoad) {
  const SearchConfig d = defaultSearchConfig();
  EXPECT_NO_THROW(validateSearch(d, "defaults"));
  EXPECT_EQ(d.parameters.size(), 3u);
  EXPECT_EQ(d.start.size(), 2u);
  const SearchConfig s = loadSearch(std::string(GRASPSIM_ASSET_DIR) + "/campaigns/search-example.yaml");
  EXPECT_EQ(s.parameters.size(), 2u);
  EXPECT_EQ(s.parameters[1].name, "grip_effort");
  EXPECT_EQ(s.campaign.cases, (std::vector<int>{0}));
  EXPECT_EQ(s.campaign.objects.size(), 4u);
}

TEST(SearchFile, BadFieldsAreNamed) {
  auto err = [](json j) { return errorOf([&] { searchFromJson(j, "s.yaml"); }); };
  EXPECT_NE(err({{"parameters", {{{"name", "b9"}, {"lo", 0}, {"hi", 1}}}}}).find("unknown control parameter 'b9'"), std::string::npos);
  EXPECT_NE(err({{"parameters", {{{"name", "b1"}, {"lo", 1}, {"hi", 1}}}}}).find("lo < hi"), std::string::npos);
  EXPECT_NE(err({{"parameters", {{{"name", "grip_effort"}, {"lo", 0}, {"hi", 1}}}}}).find("parameters.grip_effort"), std::string::npos);
  EXPECT_NE(err({{"start", {{{"b1", 5.0}}}}}).find("start[0].b1: outside"), std::string::npos);
  EXPECT_NE(err({{"start", {{{"grip_effort", 0.5}}}}}).find("not a searched parameter"), std::string::npos);
  EXPECT_NE(err({{"campaign", {{"cases", {1}}}}}).find("campaign.cases"), std::string::npos);
  EXPECT_NE(err({{"step", 0}}).find("step"), std::string::npos);
  EXPECT_NE(err({{"iterations", 1.5}}).find("iterations: expected a whole number"), std::string::npos);
  EXPECT_NE(err({{"iterations", 4294967297LL}}).find("iterations: expected a whole number"), std::string::npos);
  EXPECT_NE(err({{"seed", -1}}).find("seed: expected a whole number >= 0"), std::string::npos);
  EXPECT_NE(err({{"random_starts", true}}).find("random_starts"), std::string::npos);
  EXPECT_NE(err({{"start", json::array()}, {"random_starts", 0}}).find("no initial sets"), std::string::npos);
}

Evaluation eval(int k, double qf, double qt) {
  Evaluation e;
  e.successes = k;
  e.qf = qf;
  e.qt = qt;
  return e;
}

TEST(SearchScore, SuccessesThenQtThenQf) {
  EXPECT_TRUE(betterThan(eval(3, 9, 9), eval(2, 1, 1)));
  EXPECT_TRUE(betterThan(eval(2, 9, 1), eval(2, 1, 2)));
  EXPECT_TRUE(betterThan(eval(2, 1, 2), eval(2, 2, 2)));
  EXPECT_FALSE(betterThan(eval(2, 1, 2), eval(2, 1, 2)));  // strictly better only
  EXPECT_TRUE(betterThan(eval(1, 5, 5), eval(1, NAN, NAN)));
  EXPECT_FALSE(betterThan(eval(0, NAN, NAN), eval(0, NAN, NAN)));
}

// The objects nested in campaign and search files (trial, planner, control overrides; a search's
// campaign) are read strictly when the file is loaded; their errors name the file and full path.
std::string campaignError(const json& j) { return errorOf([&] { campaignFromJson(j, "c.yaml"); }); }

TEST(CampaignOverrides, AreCheckedOnLoadNamingTheFile) {
  EXPECT_EQ(campaignError({{"trial", {{"lift", 0.1}}}}).rfind("c.yaml: trial: unknown field 'lift' (known: lift_height", 0), 0u);
  EXPECT_EQ(campaignError({{"trial", {{"hold_time", "long"}}}}), "c.yaml: trial.hold_time: expected a number");
  EXPECT_EQ(campaignError({{"planner", {{"keep", 1.5}}}}), "c.yaml: planner.keep: expected a whole number");
  EXPECT_EQ(campaignError({{"planner", {{"seed", -1}}}}), "c.yaml: planner.seed: expected a whole number >= 0");
  EXPECT_EQ(campaignError({{"planner", {{"weights", {{"orth", 1}, {"ortho", 2}}}}}}),
            "c.yaml: planner.weights: unknown field 'ortho' (known: orth, force, torque, simultaneous)");
  EXPECT_EQ(campaignError({{"planner", {{"arm_home", {0, "x"}}}}}), "c.yaml: planner.arm_home: expected a list of numbers");
  // zmin alone is checked against zmax when the database gives it; against a given zmax at once.
  EXPECT_EQ(campaignError({{"planner", {{"zmin", 0.5}, {"zmax", 0.10}}}}), "c.yaml: planner: 'zmin' must satisfy 0 < zmin <= zmax");
  EXPECT_EQ(campaignError({{"planner", {{"zmin", -0.1}}}}), "c.yaml: planner: 'zmin' must satisfy 0 < zmin <= zmax");
  EXPECT_EQ(campaignError({{"planner", {{"height_source", "sonar"}}}}).rfind("c.yaml: planner.height_source:", 0), 0u);
  EXPECT_EQ(campaignError({{"control", {{"grip_effort", -1}}}}), "c.yaml: control: 'grip_effort' must be a finite number > 0");
  EXPECT_EQ(campaignError({{"trial", 5}}), "c.yaml: trial: expected an object (key: value pairs)");
  EXPECT_EQ(campaignError({{"trial", {{"solver_iterations", 0}}}}), "c.yaml: trial.solver_iterations: must be an integer in 1..1000");
  EXPECT_EQ(campaignError({{"trial", {{"max_contacts_per_pair", 65}}}}),
            "c.yaml: trial.max_contacts_per_pair: must be an integer in 1..64");
}

TEST(CampaignOverrides, ReachThePlannedTrials) {
  const CampaignConfig c = campaignFromJson(
      json{{"objects", {"block"}}, {"supports", {0}}, {"cases", {1}},
           {"trial", {{"hold_time", 2.5}, {"dt", 0.0005}, {"solver_iterations", 20}, {"max_contacts_per_pair", 4}}},
           {"planner", {{"zmax", 0.12}, {"weights", {{"torque", 3}}}, {"volume", "view_cone"}, {"seed", 9}}}},
      "c.yaml");
  const auto trials = planTrials(c, GRASPSIM_ASSET_DIR);
  ASSERT_EQ(trials.size(), 1u);
  const TrialConfig& t = trials[0].config;
  EXPECT_EQ(t.hold_time, 2.5);
  EXPECT_EQ(t.physics.dt, 0.0005);  // the trials' own default is kTrialDt, 1 ms
  EXPECT_EQ(t.physics.solver_iterations, 20);
  EXPECT_EQ(t.physics.contact.max_contacts_per_pair, 4);
  EXPECT_EQ(t.planner.zmax, 0.12);
  EXPECT_EQ(t.planner.weights.torque, 3.0);
  EXPECT_EQ(t.planner.weights.orth, PlannerConfig().weights.orth);  // the others keep their defaults
  EXPECT_EQ(t.planner.volume, BoundingVolumeKind::ViewCone);
  EXPECT_EQ(t.planner.seed, 9u);
}

TEST(SearchFile, NestedCampaignErrorsCarryTheFullPath) {
  auto err = [](const json& j) { return errorOf([&] { searchFromJson(j, "s.yaml"); }); };
  EXPECT_EQ(err({{"campaign", {{"control", {{"b1", "x"}}}}}}), "s.yaml: campaign.control.b1: expected a number");
  EXPECT_EQ(err({{"campaign", {{"planner", {{"keep", true}}}}}}), "s.yaml: campaign.planner.keep: expected a whole number");
  EXPECT_EQ(err({{"parameters", {{{"name", "b1"}, {"lo", 0}}}}}), "s.yaml: parameters[0].hi: required");
  EXPECT_EQ(err({{"start", {3}}}), "s.yaml: start[0]: expected an object (key: value pairs)");
}

TEST(PlannerConfigFile, ReadsOverTheGivenConfig) {
  PlannerConfig p;
  p.seed = 4;
  plannerConfigFromJson(json{{"closing", {{"s_max", 1.25}}}, {"arm_home", {0, 0, 0, 0, 0, 0, 0.5}}}, p, "planner.json");
  EXPECT_EQ(p.closing.s_max, 1.25);
  EXPECT_EQ(p.arm_home.back(), 0.5);
  EXPECT_EQ(p.seed, 4u);
  EXPECT_EQ(plannerConfigToJson(p)["closing"]["s_max"], 1.25);
  EXPECT_EQ(errorOf([&] { plannerConfigFromJson(json{{"threads", 0}}, p, "planner.json"); }),
            "planner.json: 'threads' must be in 1..64");
  EXPECT_EQ(errorOf([&] { plannerConfigFromJson(json{{"volume", 1}}, p, "planner.json"); }),
            "planner.json: volume: expected \"prism\" or \"view_cone\"");
}

}  // namespace
}  // namespace graspsim
