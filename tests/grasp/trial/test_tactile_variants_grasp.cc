// The case-2 tactile controller (eq. 5) grasps and lifts with every tactile sensor variant the
// scene format offers (docs/scene-format.md, "Tactile sensor variants"): noisy 12-bit readings with
// a noise floor, the real DSA's 30 Hz frames, a coarse 4 x 4 and a fine 28 x 12 grid, and curved
// pads. Each runs the block's full case-2 trial on ODE with the SDH's six pads rewritten in a
// mirror of the asset directory, checks the lift, the hand-object contacts and that eq. 5 ran on
// the variant's frames (the trial's control stream replayed into the controller).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>

#include "core/io/scene_xml.h"
#include "grasp/results/outcome.h"
#include "grasp/trial/trial.h"
#include "grasp/trial/trial_replay.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

struct PadVariant {
  const char* name;
  const char* grid;   // replaces every pad's rows, cols and pitch; empty: the SDH's own
  const char* extra;  // more tactile attributes for every pad
  std::function<bool(const TactileParams&)> applied;  // what the trial's pads must then be
};

// A mirror of the asset directory (every entry a symlink) whose robots/sdh.xml has each tactile
// pad rewritten: scene includes are resolved from the path given, so the robot cell reads it.
std::string mirrorAssets(const PadVariant& v, const fs::path& root) {
  const fs::path assets(GRASPSIM_ASSET_DIR);
  fs::create_directories(root / "robots");
  for (const auto& e : fs::directory_iterator(assets))
    if (e.path().filename() != "robots") fs::create_symlink(e.path(), root / e.path().filename());
  for (const auto& e : fs::directory_iterator(assets / "robots"))
    if (e.path().filename() != "sdh.xml") fs::create_symlink(e.path(), root / "robots" / e.path().filename());
  std::ifstream in(assets / "robots" / "sdh.xml");
  std::stringstream text;
  text << in.rdbuf();
  const std::regex pad(R"re((kind="tactile"[^/]*?)(rows="\d+" cols="\d+" pitch="[0-9.]+")(\s*/>))re");
  const std::string grid = *v.grid ? v.grid : "$2";
  const std::string sdh = std::regex_replace(text.str(), pad, "$1" + grid + " " + v.extra + "$3");
  EXPECT_NE(sdh, text.str()) << "no pad rewritten";
  std::ofstream(root / "robots" / "sdh.xml") << sdh;
  return root.string();
}

void expectGraspAndLift(const PadVariant& v) {
  const fs::path root = fs::temp_directory_path() / ("graspsim_padvariant_" + std::string(v.name) + "_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string assets = mirrorAssets(v, root / "assets");
  TrialConfig c;
  c.object.name = "block";
  c.case_id = 2;
  c.engine = "ode";
  c.write_report = false;
  const std::string out = (root / "trial").string();
  const TrialResult r = runTrial(c, assets, out);
  // The trial ran on the variant: its scene (scene.xml includes the mirror's robot cell) has it on all six pads.
  SceneLoadOptions load;
  load.allowed_dirs.push_back(assets);
  const SceneModelPtr scene = loadScene(out + "/scene.xml", load);
  int pads = 0;
  for (const Sensor& s : scene->sensors) {
    if (s.kind != SensorKind::Tactile) continue;
    ++pads;
    EXPECT_TRUE(v.applied(std::get<TactileParams>(s.params))) << s.name;
  }
  EXPECT_EQ(pads, 6);
  std::printf("%s: %s, lift %.1f mm, slip %.1f mm, %d contacts after the hold, eps %.3f, touch %.3f s, "
              "closed %.3f s, %.1f s wall\n", v.name, outcomeName(r.outcome), 1e3 * r.lift, 1e3 * r.slip,
              r.quality ? r.quality->contacts : -1, r.quality ? r.quality->epsilon : 0.0, r.instants.first_touch,
              r.instants.grasp, r.wall_seconds);
  EXPECT_EQ(r.outcome, Outcome::Success) << v.name << ": " << r.detail;
  EXPECT_GT(r.lift, 0.09) << v.name;  // the lift is 10 cm
  ASSERT_TRUE(r.quality.has_value()) << v.name;
  EXPECT_GE(r.quality->contacts, 3) << v.name;
  // Eq. 5 ran (all three fingers touched on the variant's pads) and the grasp finished.
  TrialReplayOptions replay;
  replay.allowed_dirs = {assets};
  const TrialReplay rp = replayTrial(out, replay);
  bool controlled = false;
  for (const ReplayStep& s : rp.report.steps) controlled = controlled || s.phase == GraspPhase::Controlling;
  EXPECT_TRUE(controlled) << v.name;
  EXPECT_TRUE(rp.report.agrees()) << v.name << ": the recorded frames must replay into the same commands";
  fs::remove_all(root);
}

TEST(TactileVariantsGrasp, NoisyTwelveBitPadsWithANoiseFloor) {
  expectGraspAndLift({"noisy", "", R"(noise="300" offset="100" bits="12" threshold="1300")",
                      [](const TactileParams& p) { return p.noise == 300 && p.bits == 12 && p.threshold == 1300; }});
}

TEST(TactileVariantsGrasp, ThirtyHertzFrames) {
  expectGraspAndLift({"dsa30hz", "", R"(frame_rate="30")", [](const TactileParams& p) { return p.frame_rate == 30; }});
}

TEST(TactileVariantsGrasp, CoarseFourByFourPads) {
  expectGraspAndLift({"coarse", R"(rows="4" cols="4" pitch="0.011 0.0051")", "",
                      [](const TactileParams& p) { return p.rows == 4 && p.cols == 4 && p.pitch_x == 0.011; }});
}

TEST(TactileVariantsGrasp, FineTwentyEightByTwelvePads) {
  expectGraspAndLift({"fine", R"(rows="28" cols="12" pitch="0.0017")", R"(spread="0.0017")",
                      [](const TactileParams& p) { return p.rows == 28 && p.cols == 12 && p.pitch_y == 0.0017; }});
}

TEST(TactileVariantsGrasp, CurvedPads) {
  expectGraspAndLift({"curved", "", R"(curvature_radius="0.03")",
                      [](const TactileParams& p) { return p.curvature_radius == 0.03; }});
}

}  // namespace
}  // namespace graspsim
