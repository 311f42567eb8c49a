#include "grasp/trial/trial.h"

#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/collision/collision_world.h"
#include "core/control/joint_trajectory.h"
#include "core/control/pd_controller.h"
#include "core/kinematics/forward.h"
#include "core/kinematics/ik.h"
#include "core/sensors/tactile_array.h"
#include "core/sim/recording.h"
#include "core/sim/simulator.h"
#include "grasp/control/control_json.h"
#include "grasp/planning/plan_json.h"
#include "grasp/quality/torque_scale.h"
#include "grasp/support/body_points.h"
#include "grasp/report/plan_report.h"
#include "grasp/trial/perception.h"
#include "grasp/trial/support_modes.h"
#include "render/png_io.h"
#include "render/report/trial_report.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

TactileControlParams controlCase(int case_id) {
  TactileControlParams p;
  if (case_id == 2) p.b2 = 1.0;  // case 2: b1 = 0, b2 = 1 (minimise the tactile net torque)
  return p;                      // case 1: b1 = b2 = 0, keep closing; tactile data unused
}

void TrialConfig::applyCase() {
  if (case_id <= 0) return;  // case 0: the weights are given
  const TactileControlParams weights = controlCase(case_id);
  control.b1 = weights.b1;
  control.b2 = weights.b2;
  control.b3 = weights.b3;
}

std::string TrialConfig::defaultId() const {
  std::ostringstream out;
  out << object.label() << "_s" << support << "_c" << case_id << "_" << engine << "_seed" << seed;
  // Ids name folders and URLs: anything but [A-Za-z0-9_.-] (from a mesh file's name, say) becomes _.
  std::string id = out.str();
  for (char& ch : id)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.')) ch = '_';
  if (!id.empty() && id[0] == '.') id[0] = '_';
  return id;
}

void TrialConfig::validate() const {
  auto bad = [](const std::string& f, const std::string& what) { throw InputError(SourceLoc{"trial config", 0}, "'" + f + "' " + what); };
  if (support < 0) bad("support", "must be >= 0");
  if (case_id < 0 || case_id > 2) bad("case", "must be 1 or 2 (or 0 with explicit b1 b2 b3)");
  for (auto [v, f] : {std::pair{control_period, "control_period"}, {approach_speed, "approach_speed"}, {lift_height, "lift_height"},
                      {lift_speed, "lift_speed"}, {slip_threshold, "slip_threshold"}, {record_rate, "record_rate"},
                      {wall_timeout, "wall_timeout"}})
    if (!std::isfinite(v) || v <= 0) bad(f, "must be a finite number > 0");
  if (!std::isfinite(hold_time) || hold_time < 0) bad("hold_time", "must be >= 0");
  if (approach_speed > 1) bad("approach_speed", "must be in (0, 1]");
  physics.validate();
  planner.validate();
  control.validate();
  if (control_period < physics.dt) bad("control_period", "must be >= the physics dt");
}

json TrialResult::toJson(const TrialConfig& c) const {
  auto quality = [](const TrialQuality& q) -> json {
    if (!q.valid) return nullptr;
    return {{"force_closure", q.q.force_closure}, {"epsilon", q.q.epsilon}, {"f", q.q.f}, {"t", q.q.t},
            {"volume", q.q.volume}, {"contacts", q.contacts}, {"note", q.q.note}};
  };
  json j{{"trial", id},
         {"object", c.object.label()},
         {"support", c.support},
         {"case", c.case_id},
         {"control", controlParamsToJson(control)},
         {"engine", engine},
         {"seed", seed},
         {"outcome", outcome},
         {"detail", detail},
         {"metrics", {{"f2d", f2d}, {"slip", slip}, {"lift", lift_achieved}}},
         {"quality_before_lift", quality(before_lift)},
         {"quality", quality(after_hold)},
         {"instants", {{"first_touch", first_touch}, {"grasp", grasp_done}, {"after_lift", lift_start >= 0 ? end_time : -1.0}}},
         {"simulated_time", end_time},
         {"wall_seconds", wall_seconds}};
  if (!std::isnan(c.object.friction)) j["friction"] = c.object.friction;            // --friction
  if (!std::isnan(c.object.grip_friction)) j["grip_friction"] = c.object.grip_friction;  // --grip-friction
  if (after_hold.valid)
    for (const char* k : {"force_closure", "epsilon", "f", "t", "volume"}) j["metrics"][k] = j["quality"][k];
  return j;
}

namespace {

// Hand-object contacts as grasp contacts (normals into the object) for the quality measures.
TrialQuality contactQuality(const SceneModel& m, const ContactList& contacts, int object, const BodySet& hand,
                            const Vec3& com, double rho) {
  std::vector<grasp::GraspContact> gc;
  for (const Contact& c : contacts) {
    const bool b_obj = c.body_b == object, a_obj = c.body_a == object;
    const int other = b_obj ? c.body_a : a_obj ? c.body_b : -1;
    if (other < 0 || !hand.hasBody(other) || c.normal_force <= 0) continue;
    const int ga = c.body_a >= 0 ? m.bodies[c.body_a].geometries[c.geom_a].material : 0;
    const int gb = c.body_b >= 0 ? m.bodies[c.body_b].geometries[c.geom_b].material : 0;
    gc.push_back({c.p_W, b_obj ? c.n_W : Vec3(-c.n_W), m.contact(ga, gb).friction});
  }
  TrialQuality q;
  q.contacts = static_cast<int>(gc.size());
  grasp::QualityOptions opt;
  opt.rho = rho;
  q.q = grasp::evaluateGrasp(gc, com, opt);
  q.valid = true;
  return q;
}

bool handTouches(const ContactList& contacts, int object, const BodySet& hand) {
  for (const Contact& c : contacts)
    if ((c.body_a == object && hand.hasBody(c.body_b)) || (c.body_b == object && hand.hasBody(c.body_a))) return true;
  return false;
}

}  // namespace

TrialResult runTrial(const TrialConfig& cfg_in, const std::string& asset_dir, const std::string& out_dir) {
  TrialConfig cfg = cfg_in;
  cfg.applyCase();
  cfg.planner.seed = cfg.seed;
  cfg.physics.engine = cfg.engine;
  cfg.physics.seed = static_cast<unsigned>(cfg.seed);
  cfg.validate();
  const auto wall0 = std::chrono::steady_clock::now();
  TrialResult r;
  r.id = cfg.id.empty() ? cfg.defaultId() : cfg.id;
  r.engine = cfg.engine;
  r.seed = cfg.seed;
  r.control = cfg.control;
  fs::create_directories(out_dir);
  auto finish = [&](const std::string& outcome, const std::string& detail) {
    r.outcome = outcome;
    r.detail = detail;
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::ofstream(fs::path(out_dir) / "result.json") << r.toJson(cfg).dump(2) << "\n";
    if (cfg.write_report) {
      try {
        render::report::writeTrialReport(out_dir);
      } catch (const std::exception&) {
        // A report that cannot be drawn never changes the trial's result.
      }
    }
    return r;
  };

  // The scene and the object's support mode (checked by letting it settle in this engine).
  const ObjectScene scene = buildObjectScene(asset_dir, cfg.object);
  const SceneModel& m = *scene.model;
  writeObjectSceneFile(scene, asset_dir, (fs::path(out_dir) / "scene.xml").string());
  const auto modes = supportModes(scene, cfg.support + 1, cfg.engine);
  if (cfg.support >= static_cast<int>(modes.size()))
    throw InputError(SourceLoc{"--support", 0}, "object '" + cfg.object.label() + "' has " + std::to_string(modes.size()) +
                                                    " verified support modes; support " + std::to_string(cfg.support) + " does not exist");
  const SupportMode& mode = modes[cfg.support];
  const int object = scene.object_body;
  const int object_frame = m.bodies[object].frame;
  const int arm = m.device(cfg.planner.arm_device);
  const HandModel hand(scene.model, HandNames{}, cfg.planner.closing);
  const BodySet hand_set = BodySet::ofDevice(m, hand.device());

  // Home: arm at home, hand open in the parallel pre-shape, object on the table.
  SimState state = makeInitialState(m);
  const VecX home = Eigen::Map<const VecX>(cfg.planner.arm_home.data(), static_cast<Eigen::Index>(cfg.planner.arm_home.size()));
  setDeviceDofs(m, state, arm, home);
  hand.setHandJoints(state, 0.0, std::vector<double>(hand.numFingers(), 0.0));
  setFloatingPose(m, state, object_frame, mode.X_WB);

  // Perception and planning.
  render::Renderer renderer;
  const render::RenderModel render_model(m);
  const Perception seen = perceive(renderer, render_model, m, state, object);
  render::writePng((fs::path(out_dir) / "camera.png").string(), seen.image);
  if (!seen.blob.found) return finish("no_approach", "no object in the camera image: " + seen.blob.problem);
  const ApproachPlanner planner(scene.model, cfg.planner);
  const PlanResult plan = planner.plan(seen.blob.contour, seen.camera.X_WC.translation());
  json pj = planToJson(plan, cfg.planner);
  json outline = json::array();
  for (const auto& p : seen.blob.outline_px) outline.push_back({p.x(), p.y()});
  pj["blob"] = {{"area_px", seen.blob.area_px}, {"outline_px", outline}};
  std::ofstream(fs::path(out_dir) / "plan.json") << pj.dump(1) << "\n";
  if (!plan.found()) {
    const bool unreachable = plan.rejected_unreachable > 0 && plan.rejected_collision == 0;
    return finish(unreachable ? "unreachable" : "no_approach",
                  std::to_string(plan.verified) + " candidates verified: " + std::to_string(plan.rejected_collision) +
                      " collide, " + std::to_string(plan.rejected_unreachable) + " unreachable");
  }
  const Approach& a = plan.chosen();
  r.f2d = a.objective.terms.f2d;

  // Robot to the start of the approach path: arm above the object, hand in the planned pre-shape.
  std::vector<VecX> path;
  for (size_t k = 1; k < plan.arm_path.size(); ++k)
    path.push_back(Eigen::Map<const VecX>(plan.arm_path[k].data(), static_cast<Eigen::Index>(plan.arm_path[k].size())));
  setDeviceDofs(m, state, arm, path.front());
  hand.setHandJoints(state, a.phi, std::vector<double>(hand.numFingers(), 0.0));
  forwardKinematics(m, state);
  {
    CollisionWorld world(scene.model);
    world.update(state);
    if (world.inCollision(hand_set, BodySet::ofBody(object)))
      return finish("collision_initially", "the hand touches the object at the start of the approach");
  }

  Simulator sim(scene.model, cfg.physics, state);
  TactileSystem tactile(m);
  PdController pd = PdController::forDevice(m, hand.device(), PdGains{}, cfg.control_period);
  pd.holdCurrent(sim.state());
  json meta{{"trial", r.id}, {"scene_file", fs::absolute(fs::path(out_dir) / "scene.xml").string()},
            {"object", {{"name", cfg.object.label()}, {"mesh", cfg.object.mesh}, {"scale", cfg.object.scale}}},
            {"case", cfg.case_id}, {"seed", cfg.seed}};
  RecordingWriter rec((fs::path(out_dir) / "recording.gsrec").string(), m, &tactile, sim.dt(), cfg.engine, meta);
  auto record = [&] {
    const RecordedFrame frame = captureFrame(sim, &tactile);
    rec.write(frame);
    if (cfg.on_frame) cfg.on_frame(r.id, frame);
  };
  record();
  const long control_every = std::max(1L, std::lround(cfg.control_period / sim.dt()));
  const long record_every = std::max(1L, std::lround(1.0 / (cfg.record_rate * sim.dt())));
  const Device& arm_dev = m.devices[arm];
  auto commandArm = [&](const VecX& q, const VecX& qd) {
    for (size_t k = 0; k < arm_dev.dofs.size(); ++k) sim.commandKinematicJoint(arm_dev.dofs[k], q[k], qd[k]);
  };
  std::string stop;  // set when the simulation must end early: its outcome
  // Steps for `duration` (or until `done()`), calling `control(t_phase)` every control period.
  auto run = [&](double duration, auto control, auto done) {
    const double t0 = sim.time();
    while (sim.time() - t0 < duration - 1e-12) {
      if (sim.stepCount() % control_every == 0) {
        control(sim.time() - t0);
        sim.jointEfforts().setZero();
        pd.computeEfforts(sim.state(), sim.jointEfforts());
      }
      const bool ok = sim.step();
      tactile.update(sim.state(), sim.contacts(), sim.dt());
      if (!ok || sim.stepCount() % record_every == 0) record();
      if (!ok) {
        stop = "simulation_failure";
        return false;
      }
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() > cfg.wall_timeout) {
        stop = "timeout";
        return false;
      }
      if (r.first_touch < 0 && handTouches(sim.contacts(), object, hand_set)) r.first_touch = sim.time();
      if (done()) return true;
    }
    return true;
  };
  auto never = [] { return false; };
  auto failed = [&]() {
    r.end_time = sim.time();
    return finish(stop, stop == "simulation_failure" && sim.failure() ? sim.failure()->message : "wall-clock limit reached");
  };

  // Approach: the arm follows its path down to grasp height, the hand holds its pre-shape.
  VecX vmax(arm_dev.dofs.size()), amax(arm_dev.dofs.size());
  for (size_t k = 0; k < arm_dev.dofs.size(); ++k) {
    vmax[k] = m.joints[arm_dev.dofs[k]].limits.velocity;
    amax[k] = m.joints[arm_dev.dofs[k]].limits.acceleration;
  }
  const JointTrajectory approach(path, vmax, amax, cfg.approach_speed);
  VecX q, qd;
  if (!run(approach.duration() + 0.2, [&](double t) { approach.sample(t, q, qd); commandArm(q, qd); }, never)) return failed();

  // Close and control from the tactile arrays until the finger joints stop.
  TactileGraspController controller(hand, tactile, cfg.control);
  controller.start(sim.state());
  const double dtc = control_every * sim.dt();
  if (!run(cfg.control.timeout + 0.5, [&](double) { controller.update(sim.state(), dtc, pd); },
           [&] { return controller.finished(); }))
    return failed();
  r.grasp_done = sim.time();
  const double rho = grasp::torqueScale(grasp::bodyHullPoints(m, object), m.bodies[object].mass.com);
  auto com_W = [&] { return sim.bodyStates()[object].X_WB * m.bodies[object].mass.com; };
  r.before_lift = contactQuality(m, sim.contacts(), object, hand_set, com_W(), rho);
  if (!handTouches(sim.contacts(), object, hand_set)) {
    r.end_time = sim.time();
    return finish("object_missed", r.first_touch < 0 ? "no finger touched the object" : "the fingers lost the object while closing");
  }

  // Lift: the flange straight up by lift_height at lift_speed (IK every centimetre), then hold.
  const int flange = m.frame(cfg.planner.arm_flange);
  const Pose X_flange0 = sim.state().X_WF[flange];
  std::vector<VecX> lift{deviceDofs(m, sim.state(), arm)};
  const int pieces = std::max(1, static_cast<int>(std::ceil(cfg.lift_height / 0.01)));
  IkOptions ik;
  ik.seed = cfg.seed;
  for (int k = 1; k <= pieces; ++k) {
    Pose target = X_flange0;
    target.translation().z() += cfg.lift_height * k / pieces;
    const IkResult res = solveIk(m, sim.state(), arm, flange, target, lift.back(), ik);
    if (!res.success) break;
    lift.push_back(res.q);
  }
  const double piece_time = (cfg.lift_height / pieces) / cfg.lift_speed;
  const double lift_time = piece_time * (lift.size() - 1);
  const Pose X_PO0 = sim.state().X_WF[hand.palmFrame()].inverse() * sim.bodyStates()[object].X_WB;
  const double z0 = sim.bodyStates()[object].X_WB.translation().z();
  r.lift_start = sim.time();
  auto holdGrip = [&] { controller.update(sim.state(), dtc, pd); };
  if (!run(lift_time, [&](double t) {
        const double s = std::min(t / piece_time, double(lift.size() - 1) - 1e-9);
        const size_t i = static_cast<size_t>(s);
        const double w = s - i;
        commandArm((1 - w) * lift[i] + w * lift[i + 1], (lift[i + 1] - lift[i]) / piece_time);
        holdGrip();
      }, never))
    return failed();
  commandArm(lift.back(), VecX::Zero(lift.back().size()));
  if (!run(cfg.hold_time, [&](double) { holdGrip(); }, never)) return failed();
  r.end_time = sim.time();

  // Evaluate.
  const Pose X_PO1 = sim.state().X_WF[hand.palmFrame()].inverse() * sim.bodyStates()[object].X_WB;
  r.slip = (X_PO1.translation() - X_PO0.translation()).norm();
  r.lift_achieved = sim.bodyStates()[object].X_WB.translation().z() - z0;
  r.after_hold = contactQuality(m, sim.contacts(), object, hand_set, com_W(), rho);
  std::ostringstream detail;
  detail << "slip " << r.slip * 1000 << " mm, lifted " << r.lift_achieved * 1000 << " mm";
  if (!handTouches(sim.contacts(), object, hand_set) || r.lift_achieved < 0.5 * (lift.size() - 1) * cfg.lift_height / pieces)
    return finish("object_dropped", detail.str());
  if (r.slip > cfg.slip_threshold) return finish("object_slipped", detail.str());
  return finish("success", detail.str());
}

}  // namespace graspsim
