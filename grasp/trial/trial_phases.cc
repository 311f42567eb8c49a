#include "grasp/trial/trial_phases.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/control/joint_trajectory.h"
#include "core/kinematics/forward.h"
#include "core/io/durable_files.h"
#include "core/kinematics/ik.h"
#include "grasp/planning/plan_json.h"
#include "grasp/quality/torque_scale.h"
#include "grasp/quality/wrench_space.h"
#include "grasp/support/body_points.h"
#include "grasp/trial/database_heights.h"
#include "grasp/trial/free_space.h"
#include "grasp/trial/object_fit.h"
#include "render/png_io.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The approach runs this long past the end of its arm path, so the arm has settled on the path's
// last point before closing starts.
constexpr double kApproachSettleTime = 0.2;  // [s]
// Closing is given this long beyond the controller's own timeout, so the controller, not the
// phase, decides when closing has failed.
constexpr double kCloseTimeMargin = 0.5;  // [s]
// The lift's IK waypoints are this far apart along the flange's straight-up path.
constexpr double kLiftWaypointSpacing = 0.01;  // [m]
// Below this fraction of the lift height the IK reached, the object counts as dropped.
constexpr double kLiftedFraction = 0.5;

VecX toVec(const std::vector<double>& v) { return Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(v.size())); }

bool isHandObjectContact(const Contact& c, int object, const BodySet& hand) {
  return (c.body_a == object && hand.hasBody(c.body_b)) || (c.body_b == object && hand.hasBody(c.body_a));
}

}  // namespace

double wallClockNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {

// The support pose moved to the config's placement: drawn from its sampling, or as given (then a
// failed check is the user's error, named by the option).
void placeObject(TrialSetup& setup, const TrialConfig& cfg) {
  const PlacementCheck check(setup.scene.model, setup.object, homeState(setup, cfg));
  const Pose X_centre = setup.mode.X_WB;
  if (cfg.sampling) {
    setup.placement = samplePlacement(*cfg.sampling, cfg.seed, cfg.object.label(), cfg.placement.index, X_centre, check);
  } else {
    setup.placement = cfg.placement;
    const std::string problem = check.problem(placedPose(setup.placement, X_centre));
    if (!problem.empty()) {
      std::ostringstream at;
      at << "placement x " << cfg.placement.x << " m, y " << cfg.placement.y << " m, yaw " << cfg.placement.yaw << " rad";
      throw InputError(SourceLoc{"--x/--y/--yaw", 0}, at.str() + ": " + problem);
    }
  }
  setup.mode.X_WB = placedPose(setup.placement, X_centre);
}

}  // namespace

TrialSetup setupTrial(const TrialConfig& cfg, const std::string& asset_dir, const std::string& out_dir) {
  ObjectScene scene = buildObjectScene(asset_dir, cfg.object);
  if (cfg.on_note)
    for (const std::string& note : meshObjectNotes(scene, handSpan(HandModel(scene.model, HandNames{}, cfg.planner.closing))))
      cfg.on_note(note);
  writeObjectSceneFile(scene, asset_dir, (fs::path(out_dir) / "scene.xml").string());
  const SupportMode mode = supportModeOrThrow(scene, cfg.support, "--support");
  const SceneModel& m = *scene.model;
  HandModel hand(scene.model, HandNames{}, cfg.planner.closing);
  const BodySet hand_set = BodySet::ofDevice(m, hand.device());
  const int object = scene.object_body;
  const int arm = m.device(cfg.planner.arm_device);
  const double rho = torqueScale(bodyHullPoints(m, object), m.bodies[object].mass.com);
  PlannerConfig planner = cfg.planner;
  if (planner.height_source == HeightSource::Blind)
    resolveDatabaseHeights(planner, asset_dir, heightSetFor(asset_dir, cfg.object.name, !cfg.object.mesh.empty()));
  TrialSetup setup{std::move(scene), mode, {}, object, arm, std::move(hand), hand_set, rho, planner};
  placeObject(setup, cfg);
  return setup;
}

SimState homeState(const TrialSetup& setup, const TrialConfig& cfg) {
  const SceneModel& m = *setup.scene.model;
  SimState state = makeInitialState(m);
  setDeviceDofs(m, state, setup.arm, toVec(cfg.planner.arm_home));
  setup.hand.setHandJoints(state, 0.0, std::vector<double>(setup.hand.numFingers(), 0.0));
  setFloatingPose(m, state, m.bodies[setup.object].frame, setup.mode.X_WB);
  return state;
}

Perception perceivePhase(const TrialSetup& setup, const SimState& home, const std::string& out_dir) {
  const SceneModel& m = *setup.scene.model;
  // Kept per thread: a campaign worker perceives trial after trial, and a fresh renderer paid its
  // shader compiles and its targets' first-touch page faults every time.
  thread_local render::Renderer renderer;
  const render::RenderModel render_model(m);
  Perception seen = perceive(renderer, render_model, m, home, setup.object);
  render::writePng((fs::path(out_dir) / "camera.png").string(), seen.image);
  return seen;
}

PlanResult planPhase(const TrialSetup& setup, const TrialConfig& /*cfg*/, const Perception& seen, const std::string& out_dir) {
  const ApproachPlanner planner(setup.scene.model, setup.planner);
  PlanResult plan = planner.plan(seen.blob.contour, seen.camera.X_WC.translation(), &seen.heights);
  json pj = planToJson(plan, setup.planner);
  json outline = json::array();
  for (const auto& p : seen.blob.outline_px) outline.push_back({p.x(), p.y()});
  pj["blob"] = {{"area_px", seen.blob.area_px}, {"outline_px", outline}};
  writeFileAtomically((fs::path(out_dir) / "plan.json").string(), pj.dump(1) + "\n");
  return plan;
}

TrialStop noApproachStop(const PlanResult& plan) {
  const bool unreachable = plan.rejected_unreachable > 0 && plan.rejected_collision == 0;
  return {unreachable ? Outcome::Unreachable : Outcome::NoApproach,
          std::to_string(plan.verified) + " candidates verified: " + std::to_string(plan.rejected_collision) +
              " collide, " + std::to_string(plan.rejected_unreachable) + " unreachable"};
}

Placement placePhase(const TrialSetup& setup, const TrialConfig& /*cfg*/, const PlanResult& plan, const SimState& home) {
  const SceneModel& m = *setup.scene.model;
  Placement p;
  for (size_t k = 1; k < plan.arm_path.size(); ++k) p.path.push_back(toVec(plan.arm_path[k]));
  p.start = home;
  setDeviceDofs(m, p.start, setup.arm, p.path.front());
  setup.hand.setHandJoints(p.start, plan.chosen().phi, std::vector<double>(setup.hand.numFingers(), 0.0));
  forwardKinematics(m, p.start);
  CollisionWorld world(setup.scene.model);
  world.update(p.start);
  p.hand_touches_object = world.inCollision(setup.hand_set, BodySet::ofBody(setup.object));
  return p;
}

// ---------------------------------------------------------------------------------------------
// TrialSimulation

namespace {

// `scene`: the source it resolved (a foreign object's mesh file) and the scale it applied.
json recordingMeta(const ObjectScene& scene, const TrialConfig& cfg, const std::string& trial_id, const std::string& out_dir) {
  return {{"trial", trial_id}, {"scene_file", fs::absolute(fs::path(out_dir) / "scene.xml").string()},
          {"object", {{"name", scene.source.label()}, {"mesh", scene.source.mesh}, {"scale", scene.mesh_scale}}},
          {"case", cfg.case_id}, {"seed", cfg.seed}};
}

}  // namespace

TrialSimulation::TrialSimulation(const TrialSetup& setup, const TrialConfig& cfg, const SimState& start,
                                 const std::string& trial_id, const std::string& out_dir, double wall_start)
    : setup_(setup),
      cfg_(cfg),
      trial_id_(trial_id),
      sim_(setup.scene.model, cfg.physics, start),
      tactile_(*setup.scene.model, cfg.seed),  // the pads' noise stream (ideal pads draw none)
      sensors_(*setup.scene.model),
      pd_(PdController::forDevice(*setup.scene.model, setup.hand.device(), PdGains{}, cfg.control_period)),
      loop_(sim_, pd_, &tactile_, LoopTiming{cfg.control_period, cfg.record_rate}, [this] { record(); }),
      hand_(sim_, pd_),
      arm_(sim_, setup.arm, setup.scene.model->frame(cfg.planner.arm_flange)),
      tactile_io_(*setup.scene.model, tactile_),
      commanded_(setup.scene.model->devices[setup.hand.device()].dofs),
      recording_(cfg.write_recording ? (fs::path(out_dir) / "recording.gsrec").string() : std::string(),
                 *setup.scene.model, &tactile_, sim_.dt(), cfg.engine,
                 recordingMeta(setup.scene, cfg, trial_id, out_dir), controlStreamHeader()),
      wall_start_(wall_start) {
  pd_.holdCurrent(sim_.state());
  loop_.setSensorSampler(&sensors_);
  if (cfg.write_report) recording_.keepCopy();  // the report then need not read the file back
  record();
  loop_.setStopCheck([this] { return wallClockNow() - wall_start_ > cfg_.wall_timeout; });
  loop_.setStepObserver([this] {
    if (first_touch_ < 0 && handTouchesObject()) first_touch_ = sim_.time();
  });
}

ControlStreamHeader TrialSimulation::controlStreamHeader() const {
  ControlStreamHeader h;
  h.period = loop_.controlPeriod();
  for (int j : commanded_) {
    h.joints.push_back(sim_.model().joints[j].name);
    h.kp.push_back(pd_.gains(j).kp);
    h.kd.push_back(pd_.gains(j).kd);
  }
  return h;
}

void TrialSimulation::record() {
  RecordedFrame frame = captureFrame(sim_, &tactile_, &sensors_);
  frame.control = control_log_;
  control_log_.clear();  // keeps its capacity: logging a control period allocates nothing
  recording_.write(frame);
  frame.control.clear();  // live viewers get the frame without the controller's stream
  if (cfg_.on_frame) cfg_.on_frame(trial_id_, frame);
}

void TrialSimulation::finishRecording() {
  if (!control_log_.empty()) record();
}

void TrialSimulation::logControl(int kind) {
  ControlSamples& c = control_log_;
  const SimState& s = hand_.reading();
  c.kind.push_back(kind);
  c.time.push_back(s.time);
  c.q.insert(c.q.end(), s.q.data(), s.q.data() + s.q.size());
  c.qd.insert(c.qd.end(), s.qd.data(), s.qd.data() + s.qd.size());
  for (const TactileArray& a : tactile_.arrays()) {
    const TactileFrame& f = a.frame();
    c.tactile.insert(c.tactile.end(), {f.time, f.total_force, f.centroid_W.x(), f.centroid_W.y(), f.centroid_W.z(),
                                       f.normal_W.x(), f.normal_W.y(), f.normal_W.z()});
  }
  for (int j : commanded_) c.target.insert(c.target.end(), {pd_.reference(j), pd_.velocityReference(j)});
}

void TrialSimulation::startController(GraspController& controller) {
  controller.start(hand_);
  logControl(ControlSamples::kStart);
}

void TrialSimulation::updateController(GraspController& controller) {
  controller.update(hand_, loop_.controlPeriod());
  logControl(ControlSamples::kUpdate);
}

bool TrialSimulation::run(double duration, const SteppingLoop::Control& control, const SteppingLoop::Check& done) {
  last_end_ = loop_.run(duration, control, done);
  return last_end_ == LoopEnd::Elapsed || last_end_ == LoopEnd::Done;
}

TrialStop TrialSimulation::stop() const {
  if (last_end_ == LoopEnd::Failed)
    return {Outcome::SimulationFailure, sim_.failure() ? sim_.failure()->message : "wall-clock limit reached"};
  return {Outcome::Timeout, "wall-clock limit reached"};
}

bool TrialSimulation::handTouchesObject() const {
  for (const Contact& c : sim_.contacts())
    if (isHandObjectContact(c, setup_.object, setup_.hand_set)) return true;
  return false;
}

// ---------------------------------------------------------------------------------------------
// The dynamic phases

namespace {

// The free-space check at the recording's frame period, against the engine's contact distance.
FreeSpaceOptions freeSpaceOptions(const TrialConfig& cfg) {
  FreeSpaceOptions o;
  if (cfg.record_rate > 0) o.check_period = 1.0 / cfg.record_rate;
  o.contact_margin = cfg.physics.contact.margin;
  return o;
}

}  // namespace

bool approachPhase(TrialSimulation& ts, const TrialSetup& setup, const TrialConfig& cfg, const std::vector<VecX>& path) {
  const SceneModel& m = ts.sim().model();
  const Device& arm = m.devices[setup.arm];
  VecX vmax(arm.dofs.size()), amax(arm.dofs.size());
  for (size_t k = 0; k < arm.dofs.size(); ++k) {
    vmax[k] = m.joints[arm.dofs[k]].limits.velocity;
    amax[k] = m.joints[arm.dofs[k]].limits.acceleration;
  }
  const JointTrajectory approach(path, vmax, amax, cfg.approach_speed);
  if (cfg.free_space_kinematic)
    ts.skipDynamicsFor(freeSpaceSteps(setup, ts.sim().state(), approach, ts.sim().dt(), freeSpaceOptions(cfg)));
  VecX q, qd;
  return ts.run(approach.duration() + kApproachSettleTime, [&](double t) {
    approach.sample(t, q, qd);
    ts.arm().moveJoints(q, qd);
  });
}

bool closePhase(TrialSimulation& ts, GraspController& controller, const TrialConfig& cfg) {
  ts.startController(controller);
  return ts.run(cfg.control.timeout + kCloseTimeMargin, [&](double) { ts.updateController(controller); },
                [&] { return controller.finished(); });
}

LiftPath planLift(const TrialSimulation& ts, const TrialSetup& setup, const TrialConfig& cfg) {
  const SceneModel& m = ts.sim().model();
  const int flange = m.frame(cfg.planner.arm_flange);
  const Pose X_flange0 = ts.arm().flangePose();
  LiftPath lift;
  lift.waypoints.push_back(ts.arm().jointPositions());
  const int pieces = std::max(1, static_cast<int>(std::ceil(cfg.lift_height / kLiftWaypointSpacing)));
  IkOptions ik;
  ik.seed = cfg.seed;
  for (int k = 1; k <= pieces; ++k) {
    Pose target = X_flange0;
    target.translation().z() += cfg.lift_height * k / pieces;
    const IkResult res = solveIk(m, ts.arm().reading(), setup.arm, flange, target, lift.waypoints.back(), ik);
    if (!res.success) break;
    lift.waypoints.push_back(res.q);
  }
  lift.pieces = pieces;
  lift.height = cfg.lift_height;
  lift.piece_time = (cfg.lift_height / pieces) / cfg.lift_speed;
  return lift;
}

double reachableLift(const LiftPath& lift) {
  return static_cast<double>(lift.waypoints.size() - 1) * lift.height / lift.pieces;
}

std::optional<TrialStop> liftUnreachableStop(const LiftPath& lift) {
  const double reach = reachableLift(lift);
  if (reach >= kLiftedFraction * lift.height) return std::nullopt;
  std::ostringstream detail;
  detail << "the arm's IK reaches " << reach * 1000 << " mm of the " << lift.height * 1000 << " mm lift";
  return TrialStop{Outcome::LiftUnreachable, detail.str()};
}

bool liftPhase(TrialSimulation& ts, GraspController& controller, const LiftPath& lift) {
  const auto& w = lift.waypoints;
  return ts.run(lift.piece_time * (w.size() - 1), [&](double t) {
    const double s = std::min(t / lift.piece_time, double(w.size() - 1) - 1e-9);
    const size_t i = static_cast<size_t>(s);
    const double frac = s - i;
    ts.arm().moveJoints((1 - frac) * w[i] + frac * w[i + 1], (w[i + 1] - w[i]) / lift.piece_time);
    ts.updateController(controller);
  });
}

bool holdPhase(TrialSimulation& ts, GraspController& controller, const LiftPath& lift, const TrialConfig& cfg) {
  ts.arm().moveJoints(lift.waypoints.back(), VecX::Zero(lift.waypoints.back().size()));
  return ts.run(cfg.hold_time, [&](double) { ts.updateController(controller); });
}

// ---------------------------------------------------------------------------------------------
// Evaluation

QualityRecord graspQualityNow(const TrialSimulation& ts, const TrialSetup& setup) {
  const SceneModel& m = ts.sim().model();
  const int object = setup.object;
  // Hand-object contacts as grasp contacts, normals into the object.
  std::vector<GraspContact> contacts;
  for (const Contact& c : ts.sim().contacts()) {
    if (!isHandObjectContact(c, object, setup.hand_set) || c.normal_force <= 0) continue;
    const bool b_is_object = c.body_b == object;
    const int ga = c.body_a >= 0 ? m.bodies[c.body_a].geometries[c.geom_a].material : 0;
    const int gb = c.body_b >= 0 ? m.bodies[c.body_b].geometries[c.geom_b].material : 0;
    contacts.push_back({c.p_W, b_is_object ? c.n_W : Vec3(-c.n_W), m.contact(ga, gb).friction});
  }
  QualityOptions options;
  options.rho = setup.rho;
  const Vec3 com_W = ts.sim().bodyStates()[object].X_WB * m.bodies[object].mass.com;
  const GraspQuality q = evaluateGrasp(contacts, com_W, options);
  return {q.force_closure, q.epsilon, q.f, q.t, q.volume, static_cast<int>(contacts.size()), q.note};
}

ObjectInPalm objectInPalm(const TrialSimulation& ts, const TrialSetup& setup) {
  const Pose& X_WO = ts.sim().bodyStates()[setup.object].X_WB;
  return {ts.sim().state().X_WF[setup.hand.palmFrame()].inverse() * X_WO, X_WO.translation().z()};
}

TrialStop evaluatePhase(const TrialSimulation& ts, const TrialSetup& setup, const TrialConfig& cfg,
                        const ObjectInPalm& before_lift, const LiftPath& lift, TrialResult& r) {
  const ObjectInPalm after = objectInPalm(ts, setup);
  r.slip = (after.X_PO.translation() - before_lift.X_PO.translation()).norm();
  r.lift = after.z - before_lift.z;
  r.quality = graspQualityNow(ts, setup);
  std::ostringstream detail;
  detail << "slip " << r.slip * 1000 << " mm, lifted " << r.lift * 1000 << " mm";
  // Dropped: no hand contact, or it rose less than half of what the IK let the flange rise (the
  // trial stopped as lift_unreachable before lifting when that is under half the planned lift).
  const double reached = kLiftedFraction * reachableLift(lift);
  if (!ts.handTouchesObject() || r.lift < reached) return {Outcome::ObjectDropped, detail.str()};
  if (r.slip > cfg.slip_threshold) return {Outcome::ObjectSlipped, detail.str()};
  return {Outcome::Success, detail.str()};
}

}  // namespace graspsim
