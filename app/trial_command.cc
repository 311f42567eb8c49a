// graspsim trial (--object NAME | --mesh FILE [--scale S | --fit SIZE]) [--support K] [--x X --y Y --yaw A] [--case N] [--engine E] --out DIR
#include <iostream>
#include <optional>

#include "core/physics/physics_engine.h"
#include "grasp/planning/plan_json.h"
#include "grasp/trial/object_scene.h"
#include "grasp/trial/trial.h"
#include "app/commands.h"
#include "grasp/results/result_json.h"
#include "app/serve_support.h"

namespace graspsim::cli {

namespace {
struct TrialOptions {
  TrialConfig config;
  std::string out;
  std::optional<double> b1, b2, b3;
  bool no_report = false;
  bool no_recording = false;
  bool full_dynamics = false;  // --full-dynamics: no kinematic free-space approach
  ServeFlags serve;
  std::string height_source;  // "", "blind" or "depth"
  std::string planner_config;  // a planner-parameters JSON file, or ""
};
}  // namespace

std::string engineList() {
  std::string s;
  for (const auto& e : availableEngines()) s += (s.empty() ? "" : ", ") + e;
  return s;
}

Runner addTrialCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("trial", "One full grasp trial: image, plan, approach, tactile-controlled closing, lift "
                                          "and hold; writes DIR/result.json, plan.json, camera.png, recording.gsrec, "
                                          "report.png. Exit 0 on success, 1 for any other outcome.");
  auto o = std::make_shared<TrialOptions>();
  o->config.engine = kCommandDefaultEngine;
  addObjectOptions(cmd, o->config.object);
  cmd->add_option("--support", o->config.support, "Support mode (0 = most probable resting pose)")->capture_default_str();
  cmd->add_option("--x", o->config.placement.x, "Object position on the table [m] (its centre of mass; 0 = table centre)")
      ->capture_default_str();
  cmd->add_option("--y", o->config.placement.y, "Object position on the table [m]")->capture_default_str();
  cmd->add_option("--yaw", o->config.placement.yaw, "Object turn about the vertical from its support pose [rad]")
      ->capture_default_str();
  cmd->add_option("--case", o->config.case_id, "Control case: 1 (b1 = b2 = 0) or 2 (b1 = 0, b2 = 1)")
      ->check(CLI::Range(1, 2))
      ->capture_default_str();
  cmd->add_option("--b1", o->b1, "Weight of the vertical net force F^2 (overrides --case)");
  cmd->add_option("--b2", o->b2, "Weight of the net torque T^2 (overrides --case)");
  cmd->add_option("--b3", o->b3, "Weight of the tilt reward sum z_i alpha_i (overrides --case)");
  cmd->add_option("--engine", o->config.engine, "Physics engine: " + engineList())->capture_default_str();
  cmd->add_option("--seed", o->config.seed, "Seed (planner search, engine)")->capture_default_str();
  cmd->add_option("--threads", o->config.planner.threads, "Planner verification threads")->capture_default_str();
  cmd->add_option("--config", o->planner_config, "Planner parameters as JSON, as for `plan --config` (docs/approach-objective.md)");
  cmd->add_option("--height-source", o->height_source, "Object heights for the planner: blind (database limits, the default) or depth (camera depth image)")
      ->check(CLI::IsMember({"blind", "depth"}));
  cmd->add_option("--out", o->out, "Output directory (created)")->required();
  cmd->add_flag("--no-report", o->no_report, "Skip the report PNG");
  cmd->add_flag("--no-recording", o->no_recording,
                "Write no recording.gsrec (~7 MB): the report still shows the 3D snapshots and curves, but replay and the viewer's 3D playback need the file");
  cmd->add_flag("--full-dynamics", o->full_dynamics,
                "Step the physics for the whole approach (default: its free-space part is moved kinematically; docs/method.md)");
  addServeOptions(cmd, o->serve, true);
  return [o]() {
    TrialConfig c = o->config;
    if (c.object.name.empty() && c.object.mesh.empty())
      throw InputError(SourceLoc{"graspsim trial", 0}, "give --object NAME or --mesh FILE");
    if (o->b1 || o->b2 || o->b3) {
      c.case_id = 0;
      c.control = controlCase(1);
      c.control.b1 = o->b1.value_or(0);
      c.control.b2 = o->b2.value_or(0);
      c.control.b3 = o->b3.value_or(0);
    }
    if (!o->planner_config.empty()) readPlannerConfigFile(o->planner_config, c.planner);
    if (!o->height_source.empty())
      c.planner.height_source = o->height_source == "depth" ? HeightSource::Depth : HeightSource::Blind;
    c.write_report = !o->no_report;
    c.write_recording = !o->no_recording;
    c.free_space_kinematic = !o->full_dynamics;
    const std::string id = c.id.empty() ? c.defaultId() : c.id;
    auto session = LiveSession::startIf(o->serve, o->out, viewer::ResultDirectory::Layout::Trial, id);
    if (session) {
      session->live().trialStarted(id);
      c.on_frame = [&live = session->live()](const std::string& trial, const RecordedFrame& f) { live.frame(trial, f); };
    }
    c.on_note = [](const std::string& line) { std::cerr << "graspsim trial: " << line << "\n"; };
    const TrialResult r = runTrial(c, assetDir(), o->out);
    if (session) session->live().trialFinished(r.trial, resultToJson(r).dump());
    std::cout << r.trial << ": " << outcomeName(r.outcome) << (r.detail.empty() ? "" : " (" + r.detail + ")") << "; f2D " << r.f2d;
    if (r.quality)
      std::cout << ", force closure " << (r.quality->force_closure ? "yes" : "no") << ", eps " << r.quality->epsilon
                << ", f " << r.quality->f << ", t " << r.quality->t;
    std::cout << "\nwrote " << o->out << "/result.json (" << r.wall_seconds << " s)" << std::endl;
    if (session) session->serveUntilInterrupted("trial");
    return r.succeeded() ? 0 : 1;
  };
}

}  // namespace graspsim::cli
