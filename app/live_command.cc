// graspsim live [SCENE] (--object NAME | --mesh FILE ...) [--engine E] [--out DIR] [--port P]: a live
// simulation the browser drives (keyboard, gamepad), served on 127.0.0.1 only, its commands
// carrying the per-run token printed in the URL (docs/http-api.md "Live control").
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>

#include "core/common/error.h"
#include "core/sensors/tactile_array.h"
#include "grasp/live/teleop_runner.h"
#include "viewer/server/scene_json.h"
#include "app/commands.h"
#include "app/serve_support.h"

namespace graspsim::cli {

namespace {

using json = nlohmann::json;

struct LiveOptions {
  std::string scene;   // a scene file instead of an object
  TrialConfig trial;   // object, support, placement, engine
  std::string out = "out/live";
  ServeFlags serve;
  double speed = 1.0;  // simulated seconds per wall-clock second
  double rate = 50;    // [1/s] commands
};

// 128 random bits as hex, from the system's random device (as Jupyter's token).
std::string newToken() {
  std::random_device device;
  std::ostringstream out;
  for (int i = 0; i < 4; ++i) out << std::hex << std::setw(8) << std::setfill('0') << device();
  return out.str();
}

TeleopScene liveScene(const LiveOptions& o) {
  if (!o.scene.empty()) {
    std::filesystem::create_directories(o.out);
    return teleopSceneFromFile(loadScene(o.scene, sceneLoadOptions(o.trial.object.allowed_dirs)), o.scene, o.trial.planner);
  }
  if (o.trial.object.name.empty() && o.trial.object.mesh.empty())
    throw InputError(SourceLoc{"graspsim live", 0}, "give a SCENE file, --object NAME or --mesh FILE");
  TrialConfig cfg = o.trial;
  cfg.physics.engine = cfg.engine;
  std::filesystem::create_directories(o.out);
  return teleopSceneForObject(cfg, assetDir(), o.out);
}

// The scene as the viewer draws it (docs/http-api.md "Scene"), from the header a recording of it has.
json liveSceneJson(const TeleopSession& session, const std::string& engine) {
  const TeleopScene& s = session.scene();
  const TactileSystem tactile(*s.model);
  json meta{{"command", "live"}};
  if (s.object >= 0) meta["object"] = {{"name", s.model->bodies[s.object].name}};
  Recording header_only;
  header_only.header = std::make_shared<json>(recordingHeader(*s.model, &tactile, session.dt(), engine, meta));
  return viewer::sceneToJson(*s.model, header_only);
}

// POST /api/live/command: the command parsed (400 when malformed), executed at the next step (422
// with the reason when the simulation cannot), answered with the status after it.
std::pair<int, json> executeCommand(TeleopRunner& runner, const json& body) {
  const auto t0 = std::chrono::steady_clock::now();
  TeleopCommand command;
  try {
    command = parseTeleopCommand(body);
  } catch (const InputError& e) {
    return {400, {{"ok", false}, {"error", e.what()}}};
  }
  const TeleopReply reply = runner.execute(command);
  json answer{{"ok", reply.ok}, {"cmd", teleopVerbName(command.verb)}, {"detail", reply.detail}, {"status", runner.status()}};
  if (!reply.ok) answer["error"] = reply.error;
  // [ms] from the parsed request to the answer: the wait for the next step boundary and the command itself.
  answer["server_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return {reply.ok ? 200 : 422, answer};
}

int runLive(const LiveOptions& o) {
  if (!(o.speed > 0 && o.speed <= 10)) throw InputError(SourceLoc{"--speed", 0}, "must be in (0, 10]");
  InterruptWatcher interrupt;  // before any thread starts
  TeleopOptions t;
  t.physics.engine = o.trial.engine;
  t.physics.seed = static_cast<unsigned>(o.trial.seed);
  t.out_dir = o.out;
  TeleopSession session(liveScene(o), t);
  viewer::LiveChannel live;
  live.trialStarted("live");
  TeleopRunner runner(session, o.speed, [&live](const RecordedFrame& frame, const json& status) {
    live.frame("live", frame);
    live.status(status.dump());
  });
  auto control = std::make_shared<viewer::LiveControl>();
  control->policy.token = newToken();
  control->policy.max_per_second = control->policy.burst = o.rate;
  control->execute = [&runner](const json& body) { return executeCommand(runner, body); };
  control->scene = liveSceneJson(session, o.trial.engine);
  control->status = [&runner] { return runner.status(); };
  runner.start();
  auto server = startViewer(o.out, o.serve, &live, viewer::ResultDirectory::Layout::Trial, "live", control);
  std::cout << "live simulation of '" << session.scene().model->name << "' on " << o.trial.engine << ", recordings in " << o.out
            << "\nopen " << server->url() << "?token=" << control->policy.token << "  (Ctrl+C to stop)" << std::endl;
  interrupt.wait();
  server->stop();
  runner.stop();
  return 0;
}

}  // namespace

Runner addLiveCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "live",
      "Drive the robot yourself: a live simulation of the arm, hand and object that the browser page it prints "
      "controls with the keyboard or a gamepad (move the hand by arm IK, pre-shape, open, close, the tactile "
      "controller, lift, reset, record). Recordings are trial directories OUT/live-NNN that `graspsim serve` plays. "
      "Served on 127.0.0.1 only; commands need the token in the printed URL (docs/http-api.md, \"Live control\").");
  auto o = std::make_shared<LiveOptions>();
  o->trial.engine = kCommandDefaultEngine;
  o->serve.port = 8090;
  cmd->add_option("SCENE", o->scene, "A scene file with the LWA3 and the SDH (instead of --object or --mesh)");
  addObjectOptions(cmd, o->trial.object);
  cmd->add_option("--support", o->trial.support, "Support mode of the object (0 = most probable resting pose)")->capture_default_str();
  cmd->add_option("--engine", o->trial.engine, "Physics engine: " + engineList())->capture_default_str();
  cmd->add_option("--out", o->out, "Where recordings go (OUT/live-001, ...)")->capture_default_str();
  cmd->add_option("--port", o->serve.port, "Port on 127.0.0.1 (0: any free port)")->check(CLI::Range(0, 65535))->capture_default_str();
  cmd->add_option("--web", o->serve.web, "The built viewer's directory (default: web/dist of this build)");
  cmd->add_option("--speed", o->speed, "Simulated seconds per second of wall-clock time")->capture_default_str();
  cmd->add_option("--rate", o->rate, "Commands per second accepted (429 beyond)")->check(CLI::Range(1.0, 1000.0))->capture_default_str();
  return [o]() { return runLive(*o); };
}

}  // namespace graspsim::cli
