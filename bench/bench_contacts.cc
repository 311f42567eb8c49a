// Group "contacts": contact points per geometry pair against tactile fidelity. The soda-can trial
// (support 0, case 1, ODE, no report) run with the engine's max_contacts_per_pair lowered step by
// step: its wall and CPU time, the hand-object contact points the engine keeps, and what the
// tactile pads show at the end of closing and after the hold (active cells, total force, how far
// each pad's pressure centroid moved from the default's), read back from the trial's recording.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/bench_common.h"
#include "core/sim/recording.h"
#include "grasp/results/outcome.h"
#include "grasp/trial/trial.h"
#include "grasp/trial/trial_config.h"

namespace graspsim::bench {

namespace {

// A cell counts as active above this pressure [Pa] (about 0.01 N on a 3.4 mm cell): the pads'
// low-pass filter leaves decaying traces far below it where a contact has been.
constexpr float kActivePressure = 1000.0f;
// A pad's centroid is compared between runs when it carries more than this in both [N].
constexpr double kPadTouchForce = 0.1;

// What the pads and the engine show in one recorded frame.
struct TouchFigures {
  int hand_object_contacts = 0;
  int active_cells = 0;                // cells above kActivePressure, all pads
  int touching_pads = 0;               // pads carrying more than kPadTouchForce
  double total_force = 0;              // [N] all pads
  std::vector<Vec3> centroids;         // [m] per pad: the control stream's world centroid
  std::vector<double> pad_forces;      // [N] per pad, from the same control sample
};

const RecordedFrame& frameAt(const Recording& rec, double t) {
  size_t best = 0;
  for (size_t i = 0; i < rec.frames.size(); ++i)
    if (std::abs(rec.frames[i].time - t) < std::abs(rec.frames[best].time - t)) best = i;
  return rec.frames[best];
}

// The latest control sample's pad centroids and forces at or before `t` (8 values per pad: time,
// force, centroid, normal).
void padCentroids(const Recording& rec, double t, size_t pads, TouchFigures& out) {
  for (const RecordedFrame& f : rec.frames) {
    if (f.time > t + 1e-9) break;
    const size_t n = f.control.time.size();
    if (n == 0) continue;
    out.centroids.clear();
    out.pad_forces.clear();
    const double* last = f.control.tactile.data() + (n - 1) * pads * 8;
    for (size_t p = 0; p < pads; ++p) {
      out.pad_forces.push_back(last[p * 8 + 1]);
      out.centroids.emplace_back(last[p * 8 + 2], last[p * 8 + 3], last[p * 8 + 4]);
    }
  }
}

TouchFigures touchAt(const Recording& rec, double t, const std::string& object_body, const std::vector<std::string>& hand_bodies) {
  const RecordedFrame& f = frameAt(rec, t);
  const nlohmann::json& bodies = (*rec.header)["bodies"];
  auto nameOf = [&](int b) { return b >= 0 && b < static_cast<int>(bodies.size()) ? bodies[b]["name"].get<std::string>() : ""; };
  auto isHand = [&](int b) { return std::find(hand_bodies.begin(), hand_bodies.end(), nameOf(b)) != hand_bodies.end(); };
  TouchFigures out;
  for (const Contact& c : f.contacts)
    out.hand_object_contacts += (nameOf(c.body_a) == object_body && isHand(c.body_b)) || (nameOf(c.body_b) == object_body && isHand(c.body_a));
  for (const auto& pad : f.tactile)
    for (float p : pad) out.active_cells += p > kActivePressure;
  for (double force : f.tactile_force) {
    out.total_force += force;
    out.touching_pads += force > kPadTouchForce;
  }
  padCentroids(rec, t, f.tactile_force.size(), out);
  return out;
}

// [mm] the largest move of a pad's centroid between two runs (pads that carry force in both).
double largestCentroidShift(const TouchFigures& a, const TouchFigures& b) {
  double d = 0;
  for (size_t p = 0; p < std::min(a.centroids.size(), b.centroids.size()); ++p)
    if (a.pad_forces[p] > kPadTouchForce && b.pad_forces[p] > kPadTouchForce)
      d = std::max(d, (a.centroids[p] - b.centroids[p]).norm());
  return 1000 * d;  // pads touching in only one of the runs are counted in touchingPads
}

struct ContactRun {
  TrialResult result;
  double wall = 0, cpu = 0;  // [s]
  TouchFigures closed, held;
};

ContactRun runSodaCan(int per_pair) {
  TrialConfig cfg;
  cfg.object.name = "soda_can";
  cfg.engine = "ode";
  cfg.write_report = false;
  cfg.physics.contact.max_contacts_per_pair = per_pair;
  const auto dir = std::filesystem::temp_directory_path() / ("graspsim_bench_contacts_" + std::to_string(per_pair));
  std::filesystem::remove_all(dir);
  ContactRun run;
  const std::clock_t c0 = std::clock();
  const auto t0 = Clock::now();
  run.result = runTrial(cfg, GRASPSIM_ASSET_DIR, dir.string());
  run.wall = secondsSince(t0);
  run.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  const Recording rec = readRecording((dir / "recording.gsrec").string());
  const std::vector<std::string> hand = {"sdh_palm", "sdh_f1_base", "sdh_f1_proximal", "sdh_f1_distal", "sdh_f2_base", "sdh_f2_proximal",
                                         "sdh_f2_distal", "sdh_thumb_base", "sdh_thumb_proximal", "sdh_thumb_distal"};
  run.closed = touchAt(rec, run.result.instants.grasp, "soda_can", hand);
  run.held = touchAt(rec, rec.frames.back().time, "soda_can", hand);
  std::filesystem::remove_all(dir);
  return run;
}

std::string describe(const ContactRun& r, const ContactRun& reference) {
  std::ostringstream s;
  s.precision(3);
  const QualityRecord q = r.result.quality.value_or(QualityRecord{});
  s << outcomeName(r.result.outcome) << ", eps " << q.epsilon << ", f " << q.f << ", t " << q.t << "; CPU " << r.cpu << " s; closed: " << r.closed.hand_object_contacts << " hand-object contacts, "
    << r.closed.touching_pads << " pads touching, " << r.closed.active_cells << " active cells, " << r.closed.total_force << " N, centroid shift " << largestCentroidShift(r.closed, reference.closed)
    << " mm; held: " << r.held.hand_object_contacts << " contacts, " << r.held.touching_pads << " pads, " << r.held.active_cells << " cells, " << r.held.total_force
    << " N, centroid shift " << largestCentroidShift(r.held, reference.held) << " mm";
  return s.str();
}

}  // namespace

// Not in --quick: four full trials.
void runContactGroup(const Options& o, std::vector<Row>& rows) {
  if (o.quick) return;
  const ContactRun reference = runSodaCan(8);
  for (int per_pair : {8, 4, 2, 1}) {
    const ContactRun r = per_pair == 8 ? reference : runSodaCan(per_pair);
    std::fprintf(stderr, "  contacts: %d per pair: %.2f s wall\n", per_pair, r.wall);
    rows.push_back({"contacts", "soda-can trial (ode), max " + std::to_string(per_pair) + " contacts per pair", "s wall",
                    Stats::of({r.wall}), "", {}, describe(r, reference)});
  }
}

}  // namespace graspsim::bench
