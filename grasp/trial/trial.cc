#include "grasp/trial/trial.h"

#include <cmath>
#include <filesystem>

#include "core/common/error.h"
#include "core/io/durable_files.h"
#include "grasp/report/trial_report.h"
#include "grasp/results/result_json.h"
#include "grasp/trial/shared_approach.h"
#include "grasp/trial/trial_phases.h"

namespace graspsim {

namespace fs = std::filesystem;

TrialResult resultIdentity(const TrialConfig& cfg) {
  TrialResult r;
  r.trial = cfg.id.empty() ? cfg.defaultId() : cfg.id;
  r.object = cfg.object.label();
  r.support = cfg.support;
  r.case_id = cfg.case_id;
  r.control = cfg.control;
  r.engine = cfg.engine;
  r.seed = cfg.seed;
  r.placement = cfg.placement;  // a sampled one's x, y, yaw are filled in once it is drawn
  if (!std::isnan(cfg.object.friction)) r.friction = cfg.object.friction;
  if (!std::isnan(cfg.object.grip_friction)) r.grip_friction = cfg.object.grip_friction;
  return r;
}

namespace {

// The config as the trial runs it: the case's weights applied, the seed and engine passed down.
TrialConfig preparedConfig(const TrialConfig& in) {
  TrialConfig cfg = in;
  cfg.applyCase();
  cfg.planner.seed = cfg.seed;
  cfg.physics.engine = cfg.engine;
  cfg.physics.seed = static_cast<unsigned>(cfg.seed);
  cfg.validate();
  return cfg;
}

// Wall-clock time between calls: each phase's share of a trial.
class PhaseClock {
 public:
  explicit PhaseClock(double start) : last_(start) {}
  double lap() {
    const double now = wallClockNow();
    const double dt = now - last_;
    last_ = now;
    return dt;
  }

 private:
  double last_;  // [s] steady clock
};

// Writes result.json (and the report) once the outcome is known.
class TrialWriter {
 public:
  TrialWriter(const TrialConfig& cfg, std::string out_dir, double wall_start)
      : cfg_(cfg), out_dir_(std::move(out_dir)), wall_start_(wall_start) {}

  // `recording`: the trial's recording as written (the report reads recording.gsrec without it).
  TrialResult finish(TrialResult r, const TrialStop& stop, std::optional<Recording> recording = std::nullopt) const {
    r.outcome = stop.outcome;
    r.detail = stop.detail;
    writeResult(r);
    if (!cfg_.write_report) return r;
    PhaseClock clock(wallClockNow());
    try {
      // It reads result.json, plan.json and camera.png; the recording comes from memory when given.
      report::writeTrialReport(out_dir_, std::move(recording));
    } catch (const StorageError&) {
      throw;  // a full disk stops the campaign; it is not this trial's doing
    } catch (const std::exception&) {
      // A report that cannot be drawn never changes the trial's result.
    }
    r.phase_seconds.report = clock.lap();
    writeResult(r);  // again, with the report's time
    return r;
  }

 private:
  const TrialConfig& cfg_;
  void writeResult(TrialResult& r) const {
    r.wall_seconds = wallClockNow() - wall_start_;
    writeFileAtomically((fs::path(out_dir_) / "result.json").string(), resultToJson(r).dump(2) + "\n");
  }

  std::string out_dir_;
  double wall_start_;
};

// Approach, close, lift, hold and evaluate: the part of the trial that runs on the engine.
TrialStop runDynamicPhases(TrialSimulation& ts, const TrialSetup& setup, const TrialConfig& cfg,
                           const Placement& place, PhaseClock& clock, TrialResult& r) {
  PhaseTimes& times = r.phase_seconds;
  auto stopped = [&](double& phase) {
    phase += clock.lap();
    r.simulated_time = ts.sim().time();
    return ts.stop();
  };
  if (!approachPhase(ts, setup, cfg, place.path)) return stopped(times.approach);
  times.approach = clock.lap();
  const std::unique_ptr<GraspController> grasp = makeGraspController(setup.hand, ts.tactile(), cfg.control);
  GraspController& controller = *grasp;
  if (!closePhase(ts, controller, cfg)) return stopped(times.close);
  times.close = clock.lap();
  r.instants.grasp = ts.sim().time();
  r.quality_before_lift = graspQualityNow(ts, setup);
  times.evaluate = clock.lap();
  if (!ts.handTouchesObject()) {
    r.simulated_time = ts.sim().time();
    return {Outcome::ObjectMissed,
            ts.firstTouch() < 0 ? "no finger touched the object" : "the fingers lost the object while closing"};
  }
  const LiftPath lift = planLift(ts, setup, cfg);
  if (const auto stop = liftUnreachableStop(lift)) {
    times.lift = clock.lap();
    r.simulated_time = ts.sim().time();
    return *stop;
  }
  const ObjectInPalm before_lift = objectInPalm(ts, setup);
  const bool lifted = liftPhase(ts, controller, lift);
  times.lift = clock.lap();
  const bool held = lifted && holdPhase(ts, controller, lift, cfg);
  times.hold = clock.lap();
  r.simulated_time = ts.sim().time();
  r.instants.after_lift = r.simulated_time;  // the lift began: its end, or where the run stopped
  if (!held) return ts.stop();
  const TrialStop outcome = evaluatePhase(ts, setup, cfg, before_lift, lift, r);
  times.evaluate += clock.lap();
  return outcome;
}

}  // namespace

TrialResult runTrial(const TrialConfig& config, const std::string& asset_dir, const std::string& out_dir,
                     ApproachMemo* memo) {
  const TrialConfig cfg = preparedConfig(config);
  const double wall_start = wallClockNow();
  TrialResult r = resultIdentity(cfg);
  fs::create_directories(out_dir);
  const TrialWriter writer(cfg, out_dir, wall_start);
  PhaseClock clock(wall_start);
  PhaseTimes& times = r.phase_seconds;

  const TrialSetup setup = setupTrial(cfg, asset_dir, out_dir);
  for (const std::string& note : setup.scene.model->bodies[setup.object].mass_notes)
    r.object_inertia += (r.object_inertia.empty() ? "" : "; ") + note;
  r.placement = setup.placement;
  const SimState home = homeState(setup, cfg);
  times.setup = clock.lap();
  const std::string inputs = memo ? approachInputs(cfg, asset_dir, setup, home) : std::string();
  PlanResult plan;
  if (const SharedApproach* shared = memo ? memo->find(inputs) : nullptr) {
    // Perceived and planned for an earlier trial from the same inputs: no perceive time of its own.
    ApproachMemo::writeFiles(*shared, out_dir);
    plan = shared->plan;
    times.plan = clock.lap();
  } else {
    const Perception seen = perceivePhase(setup, home, out_dir);
    times.perceive = clock.lap();
    if (!seen.blob.found) return writer.finish(r, {Outcome::NoApproach, "no object in the camera image: " + seen.blob.problem});
    plan = planPhase(setup, cfg, seen, out_dir);
    times.plan = clock.lap();
    if (memo) memo->keep(inputs, plan, out_dir);
  }
  if (!plan.found()) return writer.finish(r, noApproachStop(plan));
  r.f2d = plan.chosen().objective.terms.f2d;
  const Placement place = placePhase(setup, cfg, plan, home);
  times.place = clock.lap();
  if (place.hand_touches_object)
    return writer.finish(r, {Outcome::CollisionInitially, "the hand touches the object at the start of the approach"});

  TrialSimulation ts(setup, cfg, place.start, r.trial, out_dir, wall_start);
  const TrialStop stop = runDynamicPhases(ts, setup, cfg, place, clock, r);
  ts.finishRecording();
  r.instants.first_touch = ts.firstTouch();
  return writer.finish(r, stop, ts.takeRecording());
}

}  // namespace graspsim
