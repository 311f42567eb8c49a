#include "grasp/planning/approach_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "core/collision/collision_world.h"
#include "core/kinematics/forward.h"
#include "core/kinematics/ik.h"

namespace graspsim {

const char* candidateStatusName(CandidateStatus s) {
  switch (s) {
    case CandidateStatus::Accepted: return "accepted";
    case CandidateStatus::MissedBoundary: return "missed_boundary";
    case CandidateStatus::Collision: return "collision";
    case CandidateStatus::Unreachable: return "unreachable";
  }
  return "?";
}

const char* heightSourceName(HeightSource s) { return s == HeightSource::Depth ? "depth" : "blind"; }

void PlannerConfig::validate() const {
  auto bad = [](const std::string& field, const std::string& what) {
    throw InputError(SourceLoc{"planner config", 0}, "'" + field + "' " + what);
  };
  auto finite = [&](double v, const char* f) {
    if (!std::isfinite(v)) bad(f, "must be finite");
  };
  for (auto [v, f] : {std::pair{h_touch, "h_touch"}, {xy_radius, "xy_radius"}, {phi_max, "phi_max"},
                      {descent_clearance, "descent_clearance"}, {descent_step, "descent_step"},
                      {touch_backoff, "touch_backoff"}, {a1, "a1"}, {a2, "a2"}, {top_clearance, "top_clearance"},
                      {touch_below_top, "touch_below_top"}, {touch_band_depth, "touch_band_depth"}})
    finite(v, f);
  // zmin and zmax may still be NaN here ("database"): resolveBlindHeights() fills them in.
  for (auto [v, f] : {std::pair{zmax, "zmax"}, {zmin, "zmin"}})
    if (std::isinf(v)) bad(f, "must be finite");
  if (!std::isnan(zmin) && !(zmin > 0)) bad("zmin", "must satisfy 0 < zmin <= zmax");
  if (!std::isnan(zmin) && !std::isnan(zmax) && !(zmin <= zmax)) bad("zmin", "must satisfy 0 < zmin <= zmax");
  if (!(h_touch > 0)) bad("h_touch", "must satisfy 0 < h_touch < zmin");
  if (!std::isnan(zmin) && !(h_touch < zmin)) bad("h_touch", "must satisfy 0 < h_touch < zmin");
  if (!(top_clearance >= 0)) bad("top_clearance", "must be >= 0");
  if (!(touch_below_top >= 0)) bad("touch_below_top", "must be >= 0");
  if (!(touch_band_depth >= touch_below_top)) bad("touch_band_depth", "must be >= touch_below_top");
  if (global_samples < 1 || global_samples > 10'000'000) bad("global_samples", "must be in 1..1e7");
  if (max_verified < 1) bad("max_verified", "must be >= 1");
  if (keep < 1) bad("keep", "must be >= 1");
  if (refine_iterations < 0) bad("refine_iterations", "must be >= 0");
  if (!(descent_step > 0)) bad("descent_step", "must be > 0");
  if (closing_steps < 1) bad("closing_steps", "must be >= 1");
  if (!(phi_max >= 0 && phi_max <= kPi / 2)) bad("phi_max", "must be in [0, pi/2]");
  if (threads < 1 || threads > 64) bad("threads", "must be in 1..64");
  if (arm_home.size() != 7) bad("arm_home", "needs one value per arm joint");
}

void resolveBlindHeights(PlannerConfig& config, double database_zmin, double database_zmax) {
  if (std::isnan(config.zmin)) config.zmin = database_zmin;
  if (std::isnan(config.zmax)) config.zmax = database_zmax;
  config.validate();
}

ApproachPlanner::ApproachPlanner(SceneModelPtr robot, PlannerConfig config, HandNames names)
    : model_(robot), config_(config), hand_(robot, std::move(names), config.closing) {
  config_.validate();
  if (config_.height_source == HeightSource::Blind && (std::isnan(config_.zmin) || std::isnan(config_.zmax)))
    throw InputError(SourceLoc{"planner config", 0},
                     "'zmin' and 'zmax' are not set: blind planning takes them from the object database "
                     "(resolveBlindHeights) or the config");
  const Device& arm = model_->devices[model_->device(config_.arm_device)];
  if (arm.dofs.size() != config_.arm_home.size())
    throw InputError(SourceLoc{"planner config", 0}, "'arm_home' has " + std::to_string(config_.arm_home.size()) +
                                                         " values for " + std::to_string(arm.dofs.size()) + " arm joints");
}

PlanHeights ApproachPlanner::planHeights(const MeasuredHeights* measured) const {
  PlanHeights h;
  h.source = config_.height_source;
  if (h.source == HeightSource::Blind) {
    h.zmax = config_.zmax;
    h.touch_low = h.touch_high = config_.h_touch;
    return h;
  }
  if (!measured || !(measured->pixels > 0) || !std::isfinite(measured->top) || measured->top <= 0)
    throw InputError(SourceLoc{"planner config", 0}, "'height_source' is depth but the depth image shows no object height");
  h.measured_top = measured->top;
  h.zmax = measured->top + config_.top_clearance;
  // The band never reaches below the blind touch height (the fingertips stay clear of the table).
  h.touch_high = std::max(config_.h_touch, measured->top - config_.touch_below_top);
  h.touch_low = std::min(h.touch_high, std::max(config_.h_touch, measured->top - config_.touch_band_depth));
  return h;
}

Approach ApproachPlanner::evaluate(double x, double y, double theta, double phi, double h, const BoundingVolume& volume) const {
  Approach a;
  a.x = x, a.y = y, a.theta = theta, a.phi = phi, a.h = h;
  a.objective = evaluateApproach(volume.crossSection(h), hand_.fingerPaths(x, y, theta, phi), config_.weights);
  if (!a.objective.valid) {
    a.status = CandidateStatus::MissedBoundary;
    a.detail = a.objective.invalid_reason;
    return a;
  }
  a.z = hand_.palmHeightForTouch(h);
  a.score = config_.a1 * (h - volume.zmax) + config_.a2 * a.objective.terms.f2d;
  a.status = CandidateStatus::Accepted;  // pending verification
  return a;
}

// The collision world of the verifications: the robot plus the bounding volume as convex solid
// pieces. Building it (FCL's bounding volume trees of every mesh) cost a tenth of a trial's CPU
// when each candidate built its own; now plan() builds one, and each candidate checks in a copy,
// which shares the immutable FCL geometry and starts from the same poses and broad phase, so a
// verification does not depend on which candidates ran before it (or on the thread count).
struct ApproachPlanner::CheckWorld {
  CollisionWorld world;
  BodySet hand, arm, obstacles, table;
  BodySet hand_but_tips, tips;  // the distal links touch the volume at the end of the closing
  CheckWorld(SceneModelPtr model, const HandModel& hand_model, const std::string& arm_device, const BoundingVolume& volume)
      : world(model) {
    hand = BodySet::ofDevice(*model, model->devices[hand_model.device()].name);
    arm = BodySet::ofDevice(*model, arm_device);
    for (size_t b = 0; b < model->bodies.size(); ++b)
      if (model->bodies[b].kind == BodyKind::Fixed) obstacles.addBody(static_cast<int>(b));
    table = obstacles;
    int k = 0;
    for (const TriMesh& piece : volume.convexPieces())
      obstacles.addExtra(world.addExtraGeometry("bounding_volume_" + std::to_string(k++),
                                                MeshShape{std::make_shared<const TriMesh>(piece), "bounding volume", nullptr, {}},
                                                Pose::Identity(), ExtraMode::Convex));
    hand_but_tips = hand;
    for (int i = 0; i < hand_model.numFingers(); ++i) {
      const int tip = model->frames[hand_model.distalFrame(i)].body;
      tips.addBody(tip);
      hand_but_tips.removeBody(tip);
    }
  }
};

namespace {

// One candidate's verification: the planner's parts it needs and the candidate being checked.
// Each check returns false (with the candidate's status and detail set) when it rejects.
struct Verification {
  const SceneModel& m;
  const HandModel& hand;
  const PlannerConfig& config;
  ApproachPlanner::CheckWorld& check;
  Approach& a;
  SimState s;
  Pose X_grasp;
  double z_top;  // [m] palm height where the descent starts

  bool reject(CandidateStatus status, std::string detail, std::string phase, double palm_z) {
    a.status = status;
    a.detail = std::move(detail);
    a.rejection.phase = std::move(phase);
    a.rejection.palm_z = palm_z;
    return false;
  }

  // Whether `robot` meets `obstacles` in the current pose; if so, records each colliding (link,
  // obstacle) pair once, at its deepest contact point.
  bool collides(const BodySet& robot, const BodySet& obstacles) {
    if (!check.world.inCollision(robot, obstacles)) return false;
    std::vector<double> depth;
    for (const CollisionContact& c : check.world.contacts(robot, obstacles, 1)) {
      CollisionHit hit{m.bodies[c.a.body].name, obstacleName(c.b), c.p_W};
      auto& hits = a.rejection.hits;
      auto same = std::find_if(hits.begin(), hits.end(),
                               [&](const CollisionHit& h) { return h.link == hit.link && h.obstacle == hit.obstacle; });
      if (same == hits.end() && static_cast<int>(hits.size()) < Rejection::kMaxHits) {
        hits.push_back(hit);
        depth.push_back(c.depth);
      } else if (same != hits.end() && c.depth > depth[same - hits.begin()]) {
        *same = hit;
        depth[same - hits.begin()] = c.depth;
      }
    }
    return true;
  }

  // A fixed body's name, or "bounding_volume" for any of the volume's convex pieces.
  std::string obstacleName(const ElementId& e) const { return e.isExtra() ? "bounding_volume" : m.bodies[e.body].name; }

  // Closing parameters at touch, from each finger's 2D travel.
  bool closingAtTouch() {
    const int nf = hand.numFingers();
    a.closing.assign(nf, 0.0);
    for (int i = 0; i < nf; ++i) {
      a.closing[i] = hand.closingForTravel(s, X_grasp, a.phi, i, a.objective.touches[i].travel);
      if (!std::isfinite(a.closing[i]))
        return reject(CandidateStatus::MissedBoundary, "finger " + std::to_string(i + 1) + " cannot close far enough to touch",
                      "closing_range", a.z);
    }
    return true;
  }

  // Descent in the pre-shape from above zmax to grasp height.
  bool descentIsFree() {
    hand.setHandJoints(s, a.phi, std::vector<double>(hand.numFingers(), 0.0));
    for (double z = z_top;; z -= config.descent_step) {
      z = std::max(z, a.z);
      hand.placeHand(s, HandModel::handDownPose(a.x, a.y, z, a.theta));
      check.world.update(s);
      if (collides(check.hand, check.obstacles))
        return reject(CandidateStatus::Collision, "hand collides during the descent at palm height " + std::to_string(z) + " m",
                      "descent", z);
      if (z <= a.z) return true;
    }
  }

  // Closing until just before touch: nothing but the distal links (whose pads make the touch) may
  // meet the volume, and nothing at all the table.
  bool closingIsFree() {
    const int nf = hand.numFingers();
    for (int k = 1; k <= config.closing_steps; ++k) {
      std::vector<double> c(nf);
      for (int i = 0; i < nf; ++i) {
        const double travel = a.objective.touches[i].travel * k / config.closing_steps;
        const double target = std::max(0.0, travel - config.touch_backoff);
        c[i] = hand.closingForTravel(s, X_grasp, a.phi, i, target);
        if (!std::isfinite(c[i])) c[i] = a.closing[i];
      }
      hand.setHandJoints(s, a.phi, c);
      hand.placeHand(s, X_grasp);
      check.world.update(s);
      if (collides(check.hand_but_tips, check.obstacles) || collides(check.tips, check.table)) {
        a.rejection.closing_step = k;
        return reject(CandidateStatus::Collision, "the hand collides while closing (step " + std::to_string(k) + " of " +
                                                      std::to_string(config.closing_steps) + ")", "closing", a.z);
      }
    }
    return true;
  }

  // The arm must reach the grasp pose and the start of the descent within limits, and stay clear
  // of the table and the volume at the grasp pose.
  bool armReachesFreely() {
    const int arm = m.device(config.arm_device);
    const int flange = m.frame(config.arm_flange);
    SimState arm_state = makeInitialState(m);
    const Pose X_flange_palm = arm_state.X_WF[flange].inverse() * arm_state.X_WF[hand.palmFrame()];
    VecX home = Eigen::Map<const VecX>(config.arm_home.data(), static_cast<Eigen::Index>(config.arm_home.size()));
    IkOptions ik;
    ik.seed = config.seed;
    ik.restarts = 8;
    setDeviceDofs(m, arm_state, arm, home);
    const IkResult top = solveIk(m, arm_state, arm, flange, HandModel::handDownPose(a.x, a.y, z_top, a.theta) * X_flange_palm.inverse(), home, ik);
    if (!top.success)
      return reject(CandidateStatus::Unreachable, "arm cannot reach the descent start: " + top.failure, "arm_reach", z_top);
    const IkResult bottom = solveIk(m, arm_state, arm, flange, X_grasp * X_flange_palm.inverse(), top.q, ik);
    if (!bottom.success)
      return reject(CandidateStatus::Unreachable, "arm cannot reach the grasp pose: " + bottom.failure, "arm_reach", a.z);
    setDeviceDofs(m, arm_state, arm, bottom.q);
    hand.setHandJoints(arm_state, a.phi, std::vector<double>(hand.numFingers(), 0.0));
    forwardKinematics(m, arm_state);
    check.world.update(arm_state);
    if (collides(check.arm, check.obstacles))
      return reject(CandidateStatus::Collision, "the arm collides with the table or the object's volume at the grasp pose",
                    "arm", a.z);
    a.arm_q.assign(bottom.q.data(), bottom.q.data() + bottom.q.size());
    return true;
  }
};

}  // namespace

std::shared_ptr<const ApproachPlanner::CheckWorld> ApproachPlanner::checkWorld(const BoundingVolume& volume) const {
  return std::make_shared<const CheckWorld>(model_, hand_, config_.arm_device, volume);
}

void ApproachPlanner::verify(Approach& a, const BoundingVolume& volume) const { verifyIn(*checkWorld(volume), a, volume); }

void ApproachPlanner::verifyIn(const CheckWorld& world, Approach& a, const BoundingVolume& volume) const {
  CheckWorld check = world;  // this candidate's poses; the geometry is shared
  const SceneModel& m = *model_;
  Verification v{m, hand_, config_, check, a, makeInitialState(m), HandModel::handDownPose(a.x, a.y, a.z, a.theta),
                 descentStartHeight(a, volume.zmax)};
  if (!v.closingAtTouch() || !v.descentIsFree() || !v.closingIsFree() || !v.armReachesFreely()) return;
  a.status = CandidateStatus::Accepted;
  a.detail.clear();
  a.rejection = {};
}

double ApproachPlanner::descentStartHeight(const Approach& a, double zmax) const {
  const double tip_below_palm = a.z - a.h;  // roughly the hand's reach below the palm
  return zmax + config_.descent_clearance + tip_below_palm;
}

std::vector<std::vector<double>> ApproachPlanner::armPath(const Approach& a, double zmax) const {
  // Home, then the descent start, then every 2 cm down to the grasp height, each by IK from the
  // previous solution so the path is continuous and the hand stays vertical.
  const SceneModel& m = *model_;
  const int arm = m.device(config_.arm_device);
  const int flange = m.frame(config_.arm_flange);
  SimState s = makeInitialState(m);
  VecX q = Eigen::Map<const VecX>(config_.arm_home.data(), static_cast<Eigen::Index>(config_.arm_home.size()));
  setDeviceDofs(m, s, arm, q);
  const Pose X_flange_palm = s.X_WF[flange].inverse() * s.X_WF[hand_.palmFrame()];
  std::vector<std::vector<double>> path{config_.arm_home};
  const double z_top = descentStartHeight(a, zmax);
  IkOptions ik;
  ik.seed = config_.seed;
  ik.restarts = 8;
  const int steps = std::max(1, static_cast<int>(std::ceil((z_top - a.z) / 0.02)));
  for (int k = 0; k <= steps; ++k) {
    const double z = z_top + (a.z - z_top) * k / steps;
    const IkResult r = solveIk(m, s, arm, flange, HandModel::handDownPose(a.x, a.y, z, a.theta) * X_flange_palm.inverse(), q, ik);
    if (!r.success) break;  // verify() already checked both ends
    q = r.q;
    path.emplace_back(q.data(), q.data() + q.size());
  }
  return path;
}

std::vector<Approach> ApproachPlanner::sampleCandidates(const PlanResult& plan) const {
  const PlanHeights& heights = plan.heights;
  const Vec2 c = plan.volume.crossSection(heights.touch_low).centroid();
  std::mt19937_64 rng(config_.seed);
  auto uniform = [&rng]() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<Approach> candidates;
  candidates.reserve(config_.global_samples);
  const double band = heights.touch_high - heights.touch_low;
  for (int k = 0; k < config_.global_samples; ++k) {
    const double r = config_.xy_radius * std::sqrt(uniform()), a = 2 * kPi * uniform();
    const double theta = 2 * kPi * uniform();
    // A third of the samples on the two named grips, the rest anywhere in [0, phi_max].
    const double u = uniform();
    const double phi = u < 1.0 / 6 ? 0.0 : u < 1.0 / 3 ? std::min(kPi / 3, config_.phi_max) : config_.phi_max * uniform();
    // A touch height in the band; a blind band is one height, and draws nothing (same samples as
    // before heights were searched).
    const double h = band > 0 ? heights.touch_low + band * uniform() : heights.touch_low;
    candidates.push_back(evaluate(c.x() + r * std::cos(a), c.y() + r * std::sin(a), theta, phi, h, plan.volume));
  }
  return candidates;
}

void ApproachPlanner::verifyInScoreOrder(const CheckWorld& world, std::vector<Approach>& candidates, PlanResult& result,
                                         std::vector<Approach>& accepted, std::vector<Approach>& rejected) const {
  // Score order; the index breaks ties, so the order is deterministic.
  std::vector<int> order;
  for (int k = 0; k < static_cast<int>(candidates.size()); ++k) {
    if (candidates[k].status == CandidateStatus::MissedBoundary) ++result.missed_boundary;
    else order.push_back(k);
  }
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return candidates[i].score < candidates[j].score; });
  // Batches spread over the workers, consumed in order, so the outcome does not depend on the
  // number of threads.
  auto verifyBatch = [&](std::vector<Approach*>& batch) {
    const int workers = std::min<int>(config_.threads, static_cast<int>(batch.size()));
    std::vector<std::thread> pool;
    for (int w = 0; w < workers; ++w)
      pool.emplace_back([&, w] {
        for (size_t i = w; i < batch.size(); i += workers) verifyIn(world, *batch[i], result.volume);
      });
    for (auto& t : pool) t.join();
  };
  const int batch_size = std::max(2, 2 * config_.threads);
  for (size_t next = 0; next < order.size() && result.verified < config_.max_verified &&
                        static_cast<int>(accepted.size()) < config_.keep;) {
    std::vector<Approach*> batch;
    while (next < order.size() && static_cast<int>(batch.size()) < batch_size && result.verified + static_cast<int>(batch.size()) < config_.max_verified)
      batch.push_back(&candidates[order[next++]]);
    verifyBatch(batch);
    for (Approach* a : batch) {
      ++result.verified;
      result.verified_candidates.push_back(*a);
      if (a->status == CandidateStatus::Accepted) accepted.push_back(*a);
      else {
        (a->status == CandidateStatus::Collision ? result.rejected_collision : result.rejected_unreachable)++;
        if (rejected.size() < 5) rejected.push_back(*a);
      }
    }
  }
}

Approach ApproachPlanner::refine(const CheckWorld& world, Approach best, PlanResult& result) const {
  // Coordinate steps in (x, y, theta, phi, h) that shrink when no neighbour improves; every
  // improvement is verified. The touch height is a coordinate only when the band has a width.
  const PlanHeights& heights = result.heights;
  const int dims = heights.touch_high > heights.touch_low ? 5 : 4;
  double step[5] = {0.004, 0.004, 0.08, 0.06, 0.005};
  for (int it = 0; it < config_.refine_iterations; ++it) {
    bool improved = false;
    for (int d = 0; d < dims && !improved; ++d) {
      for (double sign : {1.0, -1.0}) {
        double p[5] = {best.x, best.y, best.theta, best.phi, best.h};
        p[d] += sign * step[d];
        p[3] = std::clamp(p[3], 0.0, config_.phi_max);
        p[4] = std::clamp(p[4], heights.touch_low, heights.touch_high);
        Approach trial = evaluate(p[0], p[1], p[2], p[3], p[4], result.volume);
        if (trial.status == CandidateStatus::MissedBoundary || trial.score >= best.score) continue;
        verifyIn(world, trial, result.volume);
        ++result.verified;
        trial.refinement = true;
        result.verified_candidates.push_back(trial);
        if (trial.status != CandidateStatus::Accepted) {
          (trial.status == CandidateStatus::Collision ? result.rejected_collision : result.rejected_unreachable)++;
          continue;
        }
        best = trial;
        improved = true;
        break;
      }
    }
    if (!improved)
      for (double& s : step) s *= 0.5;
  }
  return best;
}

PlanResult ApproachPlanner::plan(const Contour2D& contour_in, const Vec3& camera_W, const MeasuredHeights* measured) const {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  result.heights = planHeights(measured);
  result.volume.kind = config_.volume;
  result.volume.contour = contour_in;
  result.volume.contour.makeCounterClockwise();
  result.volume.zmax = result.heights.zmax;
  result.volume.camera_W = camera_W;

  // Global stage: sample and evaluate f2D; verify in score order; refine the best accepted one.
  std::vector<Approach> candidates = sampleCandidates(result);
  result.evaluated = static_cast<int>(candidates.size());
  std::vector<Approach> accepted, rejected;
  const std::shared_ptr<const CheckWorld> world = checkWorld(result.volume);
  verifyInScoreOrder(*world, candidates, result, accepted, rejected);
  if (!accepted.empty() && config_.refine_iterations > 0) accepted.push_back(refine(*world, accepted.front(), result));
  std::stable_sort(accepted.begin(), accepted.end(), [](const Approach& a, const Approach& b) { return a.score < b.score; });
  result.ranked = accepted;
  result.best_rejected = rejected;
  if (result.found()) {
    result.arm_path = armPath(result.chosen(), result.volume.zmax);
    result.chosen_poses = handPoses(result.chosen(), result.volume.zmax);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace graspsim
