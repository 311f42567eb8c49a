// graspsim sim SCENE --engine E --duration T --out DIR: simulate any scene and record it.
// Device joints with rigid links are held by PD control at their start positions, or moved by a
// synchronous ramp to --move targets; kinematic joints stay where --set puts them.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "core/control/pd_controller.h"
#include "core/control/velocity_ramp.h"
#include "core/io/scene_xml.h"
#include "core/kinematics/forward.h"
#include "core/sensors/tactile_array.h"
#include "core/sim/recording.h"
#include "core/sim/simulator.h"
#include "core/sim/stepping_loop.h"
#include "app/commands.h"

namespace graspsim::cli {

namespace {

struct SimOptions {
  std::string scene, out, engine = kCommandDefaultEngine;
  double duration = 1.0, dt = 0.0005, record_rate = 100, control_period = 0.001;
  std::vector<std::string> set, move, allowed_dirs;
};

// "joint=value" pairs; errors name the option and the text.
std::map<int, double> parseAssignments(const SceneModel& model, const std::vector<std::string>& items, const char* option) {
  std::map<int, double> out;
  for (const auto& item : items) {
    const auto [name, v] = parseNameValue(item, option, "JOINT=VALUE");
    const int j = model.findJoint(name);
    if (j < 0) throw InputError(SourceLoc{option, 0}, "no joint named '" + name + "'");
    const JointLimits& L = model.joints[j].limits;
    if (v < L.lower || v > L.upper)
      throw InputError(SourceLoc{option, 0}, "'" + item + "' is outside the joint's limits [" + std::to_string(L.lower) +
                                                 ", " + std::to_string(L.upper) + "]");
    out[j] = v;
  }
  return out;
}

void validateSimOptions(const SimOptions& o) {
  if (!(o.duration > 0 && o.duration <= 3600)) throw InputError(SourceLoc{"--duration", 0}, "must be in (0, 3600] s");
  if (!(o.record_rate > 0 && o.record_rate <= 10000)) throw InputError(SourceLoc{"--record-rate", 0}, "must be in (0, 10000] Hz");
  if (!(o.control_period >= o.dt && o.control_period <= 0.1))
    throw InputError(SourceLoc{"--control-period", 0}, "must be between dt and 0.1 s");
}

// One synchronous ramp over every --move joint, from its initial position to its target.
struct JointRamp {
  std::vector<int> joints;
  SynchronousRamp ramp;
};
JointRamp rampFor(const SceneModel& m, const SimState& initial, const std::map<int, double>& moves) {
  JointRamp r;
  const Eigen::Index n = static_cast<Eigen::Index>(moves.size());
  VecX q0(n), q1(n), vmax(n), amax(n);
  Eigen::Index k = 0;
  for (auto [j, v] : moves) {
    r.joints.push_back(j);
    q0[k] = initial.q[j];
    q1[k] = v;
    vmax[k] = m.joints[j].limits.velocity;
    amax[k] = m.joints[j].limits.acceleration;
    ++k;
  }
  if (n > 0) r.ramp = SynchronousRamp(q0, q1, vmax, amax);
  return r;
}

// Samples recorded per sampled sensor (summary.json's "sensor_samples", by sensor name).
struct SensorCounts {
  explicit SensorCounts(const SceneModel& m) : model(m), sampled(sampledSensors(m)) {
    for (int s : sampled) per_sensor[m.sensors[s].name] = 0;
  }
  void add(const std::vector<SensorSample>& samples) {
    for (const SensorSample& s : samples) ++per_sensor[model.sensors[sampled[s.sensor]].name];
  }
  const SceneModel& model;
  std::vector<int> sampled;
  std::map<std::string, int> per_sensor;
};

// DIR/scene.xml: the simulated scene by its absolute path, so `graspsim serve DIR` can draw the
// recording (its include must lie where serve allows scene files: docs/http-api.md). Not written
// for a path or name that would need XML escaping (rare; the recording is complete without it).
void writeSceneReference(const std::string& scene, const std::string& name, const std::filesystem::path& to) {
  const std::string file = std::filesystem::absolute(scene).lexically_normal().string();
  if ((file + name).find_first_of("<>&\"") != std::string::npos) return;
  std::error_code ec;
  if (std::filesystem::equivalent(scene, to, ec)) return;  // `--out` is the scene's own folder: keep the scene
  std::ofstream out(to.string());
  out << "<?xml version=\"1.0\"?>\n<graspsim name=\"" << name << "\">\n  <include file=\"" << file << "\"/>\n</graspsim>\n";
}

// DIR/summary.json: what ran, how long it took, what was recorded, and how it ended.
void writeSummary(const SimOptions& o, const Simulator& sim, double wall, size_t frames,
                  const std::map<std::string, int>& sensor_samples) {
  nlohmann::json summary{{"scene", o.scene},
                         {"engine", o.engine},
                         {"dt", o.dt},
                         {"steps", sim.stepCount()},
                         {"simulated_time", sim.time()},
                         {"wall_time", wall},
                         {"frames", frames},
                         {"sensor_samples", sensor_samples},
                         {"status", sim.failure() ? "simulation_failure" : "ok"}};
  if (sim.failure())
    summary["failure"] = {{"kind", sim.failure()->kind}, {"body", sim.model().bodies[sim.failure()->body].name},
                          {"step", sim.failure()->step}, {"message", sim.failure()->message}};
  std::ofstream((std::filesystem::path(o.out) / "summary.json").string()) << summary.dump(2) << "\n";
}

int runSim(const SimOptions& o) {
  namespace fs = std::filesystem;
  validateSimOptions(o);
  SceneModelPtr model = loadScene(o.scene, sceneLoadOptions(o.allowed_dirs));
  const SceneModel& m = *model;

  SimState initial = makeInitialState(m);
  for (auto [j, v] : parseAssignments(m, o.set, "--set")) initial.q[j] = v;
  applyCouplings(m, initial);
  forwardKinematics(m, initial);
  const JointRamp moves = rampFor(m, initial, parseAssignments(m, o.move, "--move"));
  const std::vector<int>& moved = moves.joints;
  const SynchronousRamp& ramp = moves.ramp;

  PhysicsConfig config;
  config.engine = o.engine;
  config.dt = o.dt;
  Simulator sim(model, config, initial);
  TactileSystem tactile(m);
  SensorSampler sensors(m);
  PdController pd = PdController::forRigidDeviceJoints(m);
  pd.holdCurrent(sim.state());

  fs::create_directories(o.out);
  writeSceneReference(o.scene, m.name, fs::path(o.out) / "scene.xml");
  nlohmann::json meta{{"command", "sim"}, {"scene", o.scene}, {"dt", o.dt}, {"control_period", o.control_period}};
  RecordingWriter rec((fs::path(o.out) / "recording.gsrec").string(), m, &tactile, o.dt, o.engine, meta);
  SensorCounts sensor_samples(m);
  auto record = [&] {
    RecordedFrame frame = captureFrame(sim, &tactile, &sensors);
    sensor_samples.add(frame.sensors);
    rec.write(frame);
  };
  record();

  // Joints that --move ramps: kinematic ones are commanded directly, the others through PD.
  auto follow_ramp = [&](double t) {
    if (moved.empty()) return;
    VecX q, qd;
    ramp.sample(t, q, qd);
    for (size_t k = 0; k < moved.size(); ++k) {
      const int j = moved[k];
      if (m.bodies[m.frames[m.joints[j].frame].body].kind == BodyKind::Kinematic) sim.commandKinematicJoint(j, q[k], qd[k]);
      else pd.setReference(j, q[k], qd[k]);
    }
  };
  const auto wall0 = std::chrono::steady_clock::now();
  SteppingLoop loop(sim, pd, &tactile, LoopTiming{o.control_period, o.record_rate}, record);
  loop.setSensorSampler(&sensors);
  const LoopEnd end = loop.runSteps(std::lround(o.duration / o.dt), follow_ramp);
  // The last state is always in the recording, whatever the record rate.
  if (end != LoopEnd::Failed && !loop.recordedLastStep()) record();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  writeSummary(o, sim, wall, rec.framesWritten(), sensor_samples.per_sensor);
  std::cout << "simulated " << sim.time() << " s of '" << m.name << "' on " << o.engine << " in " << wall << " s ("
            << sim.stepCount() << " steps); recording: " << rec.path() << "\n";
  if (sim.failure()) {
    std::cerr << sim.failure()->message << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

Runner addSimCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("sim", "Simulate a scene on a physics engine and record it (DIR/recording.gsrec, "
                                        "DIR/summary.json). Device joints are held by PD control.");
  auto o = std::make_shared<SimOptions>();
  cmd->add_option("SCENE", o->scene, "Scene XML file")->required();
  cmd->add_option("--out", o->out, "Output directory (created)")->required();
  cmd->add_option("--engine", o->engine, "Physics engine: " + engineList())->capture_default_str();
  cmd->add_option("--duration", o->duration, "Simulated time [s]")->capture_default_str();
  cmd->add_option("--dt", o->dt, "Physics step [s]")->capture_default_str();
  cmd->add_option("--control-period", o->control_period, "PD control period [s]")->capture_default_str();
  cmd->add_option("--record-rate", o->record_rate, "Recorded frames per simulated second")->capture_default_str();
  cmd->add_option("--set", o->set, "Initial joint position JOINT=VALUE (repeatable)");
  cmd->add_option("--move", o->move, "Ramp joint to JOINT=VALUE during the run (repeatable; all arrive together)");
  addAllowPathOption(cmd, o->allowed_dirs);
  return [o]() { return runSim(*o); };
}

}  // namespace graspsim::cli
