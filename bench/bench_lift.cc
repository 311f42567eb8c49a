// Close-lift-hold group (issue 17 item 4): a raw MuJoCo close-lift-hold of the SDH scene
// (bench/sdh_grasp_lift.xml: close on the block, lift 10 cm at 5 cm/s, hold 1 s) next to the same
// episode through graspsim's Simulator (mujoco and ode engines) and to graspsim's full trials of
// the database block (runCampaign, one worker process, as `graspsim run` runs them), all in one
// run, alternating side by side round by round. Episodes are built untimed; trials are timed whole
// (planning, camera, settling and evaluation included: what a campaign pays per trial).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "bench/bench_campaign.h"
#include "bench/bench_common.h"
#include "bench/bench_hand.h"
#include "core/physics/physics_engine.h"

namespace graspsim::bench {

namespace {

struct LiftSide {
  std::string name;
  std::function<double(LiftSide&)> run;  // one episode or trial, returns its wall time [s], sets `note` (and `simulated`)
  std::vector<double> wall;     // [s] per round
  double simulated = 0;         // [s] of the last run
  std::string note;             // what the last run ended with
};

// The sanity check of an episode: did the block come up with the hand?
std::string liftNote(const GraspScene& scene, const GraspEnd& e) {
  const double z0 = (scene.initial.X_WF[scene.model->bodies[scene.object].frame] * scene.model->bodies[scene.object].mass.com).z();
  const double block = e.object_com.z() - z0, palm = e.palm_origin.z() - scene.X_W_palm0.translation().z();
  char b[200];
  std::snprintf(b, sizeof b, "block lifted %.1f mm, palm %.1f mm of %.0f (%s), %d hand-block contacts", 1e3 * block, 1e3 * palm,
                1e3 * scene.lift_height, std::abs(block - scene.lift_height) < 0.01 ? "held" : "NOT HELD", e.hand_contacts);
  return b;
}

LiftSide episodeSide(const GraspScene& scene, const std::string& name, std::function<std::unique_ptr<GraspSide>()> make) {
  LiftSide side{name, {}, {}, 0, ""};
  side.run = [&scene, make](LiftSide& side) {
    std::unique_ptr<GraspSide> s = make();
    const auto t0 = Clock::now();
    for (long k = 0; k < scene.steps; ++k) s->step();
    const double wall = secondsSince(t0);
    side.note = liftNote(scene, s->end());
    return wall;
  };
  return side;
}

LiftSide trialSide(const std::string& engine) {
  LiftSide side{"graspsim full trial (" + engine + "), database block", {}, {}, 0, ""};
  const std::string dir = (std::filesystem::temp_directory_path() / ("graspsim_bench_lift_" + engine)).string();
  side.run = [engine, dir](LiftSide& side) {
    const TimedCampaign t = timeCampaign({"block"}, engine, 1, dir);
    side.simulated = t.simulatedSum();
    side.note = "block, support 0, case 1, seed 1, no report, one worker process: " +
                std::string(t.results.empty() ? "no result" : outcomeName(t.results.front().outcome));
    return t.wall;
  };
  return side;
}

// One warm-up run per side, then o.runs() rounds of one run per side; the order of the sides
// rotates by one every round.
void runLiftRounds(const Options& o, std::vector<LiftSide>& sides) {
  for (int r = -1; r < o.runs(); ++r)
    for (size_t i = 0; i < sides.size(); ++i) {
      LiftSide& side = sides[(i + std::max(r, 0)) % sides.size()];
      const double wall = side.run(side);
      if (r >= 0) side.wall.push_back(wall);
    }
}

std::vector<double> perRound(const LiftSide& s, const std::function<double(double)>& f) {
  std::vector<double> v;
  for (double w : s.wall) v.push_back(f(w));
  return v;
}

}  // namespace

void runLiftGroup(const Options& o, std::vector<Row>& rows) {
  const GraspScene scene = GraspScene::loadLift();
  const std::string base = o.out.empty() ? (std::filesystem::temp_directory_path() / "graspsim_bench_sdh_lift").string()
                                         : o.out + ".sdh_grasp_lift";
  const std::string mjcf = base + ".mjcf.xml", mocap = base + ".mocap.mjcf.xml";
  std::string why;
  if (!writeMujocoLiftScene(scene, mjcf, why)) {
    std::fprintf(stderr, "  %s\n", why.c_str());
    return;
  }
  const double episode = scene.steps * scene.config.dt;
  std::vector<LiftSide> sides;
  sides.push_back(episodeSide(scene, "raw MuJoCo", [&scene, mjcf] { return makeMujocoSide(scene, mjcf); }));
  // The same episode on `graspsim export --mjcf`'s file, whose palm is a mocap body (no velocity).
  writeMujocoScene(scene, mocap, why);
  sides.push_back(episodeSide(scene, "raw MuJoCo, export --mjcf's mocap palm", [&scene, mocap] { return makeMujocoSide(scene, mocap); }));
  const std::vector<std::string> engines = availableEngines();
  for (const char* engine : {"mujoco", "ode"})
    if (std::count(engines.begin(), engines.end(), engine))
      sides.push_back(episodeSide(scene, std::string("graspsim ") + engine + " (Simulator)",
                                  [&scene, engine] { return makeGraspsimSide(scene, engine); }));
  const size_t episodes = sides.size();
  if (!o.quick)  // full trials take seconds each: full mode only
    for (const char* engine : {"mujoco", "ode"})
      if (std::count(engines.begin(), engines.end(), engine)) sides.push_back(trialSide(engine));
  for (size_t i = 0; i < episodes; ++i) sides[i].simulated = episode;
  const std::string load0 = loadAverage();
  runLiftRounds(o, sides);
  const std::string where = "; load " + load0 + " at the start, " + loadAverage() + " at the end";
  const LiftSide& raw = sides.front();
  const double raw_cost = Stats::of(raw.wall).median / raw.simulated;  // [wall s per simulated s]
  for (size_t i = 0; i < sides.size(); ++i) {
    const LiftSide& s = sides[i];
    const bool trial = i >= episodes;
    const Stats rate = Stats::of(perRound(s, [](double w) { return 1 / w; }));
    char b[160];
    std::snprintf(b, sizeof b, "%.2f simulated s per wall s (%.2f s simulated per %s); ", s.simulated / Stats::of(s.wall).median,
                  s.simulated, trial ? "trial" : "episode");
    std::vector<double> ratio;  // wall per simulated s against raw MuJoCo's, per round
    for (size_t r = 0; r < s.wall.size(); ++r) ratio.push_back((s.wall[r] / s.simulated) / (raw.wall[r] / raw.simulated));
    const std::string name = s.name + (trial ? "" : ", SDH close-lift-hold of the block");
    rows.push_back({"trial_lift", name, trial ? "trials/s" : "episodes/s", rate, i ? "wall per sim s / raw MuJoCo's" : "",
                    i ? Stats::of(ratio) : Stats{}, b + s.note + (i ? "" : "; MJCF " + mjcf) + where});
    std::fprintf(stderr, "  %-45s %.3g per s, %.3f wall s per sim s (raw MuJoCo %.3f)\n", s.name.c_str(), rate.median,
                 Stats::of(s.wall).median / s.simulated, raw_cost);
  }
}

}  // namespace graspsim::bench
