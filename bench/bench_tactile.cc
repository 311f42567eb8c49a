// Group 3, tactile: one full-hand TactileSystem::update (the SDH's six pads, 486 cells) with a
// synthetic ContactList of 12 contacts on the pads (two per pad, as a grasp's rigid contacts
// look), against the same update with no contacts (the fixed cost: filter, clamp, frame).
#include <cstdio>

#include "bench/bench_common.h"
#include "core/io/scene_xml.h"
#include "core/sensors/tactile_array.h"

namespace graspsim::bench {

void runTactileGroup(const Options& o, std::vector<Row>& rows) {
  const SceneModelPtr model = loadScene(std::string(GRASPSIM_ASSET_DIR) + "/scenes/robot_cell.xml");
  const SimState state = makeInitialState(*model);
  TactileSystem tactile(*model);
  int cells = 0;
  ContactList contacts;
  const int object = model->findBody("table");  // any body but the pads' (-1 works too)
  for (const Sensor& s : model->sensors) {
    if (s.kind != SensorKind::Tactile) continue;
    const auto& p = std::get<TactileParams>(s.params);
    cells += p.rows * p.cols;
    const Pose X_WS = state.X_WF[s.frame] * s.X_FS;
    const double lx = p.rows * p.pitch_x, ly = p.cols * p.pitch_y;
    const Vec3 local[2] = {Vec3(0.18 * lx, 0.1 * ly, 0), Vec3(-0.22 * lx, -0.15 * ly, 0)};
    for (const Vec3& q : local) {
      Contact c;
      c.body_a = s.body;  // the pad's body pushes the object (b) along the pad's outward normal
      c.body_b = object;
      c.p_W = X_WS * q;
      c.n_W = X_WS.linear().col(2);
      c.normal_force = 1.5;
      c.friction_W = 0.2 * X_WS.linear().col(0);
      contacts.push_back(c);
    }
  }
  const ContactList none;
  const double dt = 0.001;
  volatile double sink = 0;
  auto full = [&](long n) {
    for (long i = 0; i < n; ++i) tactile.update(state, contacts, dt);
    sink = sink + tactile.arrays()[0].frame().total_force;
  };
  auto empty = [&](long n) {
    for (long i = 0; i < n; ++i) tactile.update(state, none, dt);
  };
  full(100);
  double force = 0;
  int active = 0;
  for (const auto& a : tactile.arrays()) force += a.frame().total_force, active += a.frame().active_cells;
  const long nf = calibrate(full, o.warmup_seconds(), 16), ne = calibrate(empty, o.warmup_seconds(), 16);
  const double f = o.run_seconds() / o.warmup_seconds();
  std::vector<double> vf, ve, ratio;
  for (int r = 0; r < o.runs(); ++r) {
    const double a = timePer(full, static_cast<long>(nf * f)) * 1e6;
    const double b = timePer(empty, static_cast<long>(ne * f)) * 1e6;
    vf.push_back(a), ve.push_back(b), ratio.push_back(a / b);
  }
  char note[200];
  std::snprintf(note, sizeof note, "%zu pads, %d cells, %zu contacts; total pad force %.1f N of %.1f, %d active cells; %.1f ns/cell",
                tactile.arrays().size(), cells, contacts.size(), force, 1.5 * contacts.size(), active,
                Stats::of(vf).median * 1e3 / cells);
  rows.push_back({"tactile", "TactileSystem::update, no contacts", "us/update", Stats::of(ve), "", {}, note});
  rows.push_back({"tactile", "TactileSystem::update, 12 contacts", "us/update", Stats::of(vf), "with/without contacts",
                  Stats::of(ratio), note});
  std::fprintf(stderr, "  tactile: %.2f us with contacts, %.2f us without (%s)\n", Stats::of(vf).median,
               Stats::of(ve).median, note);
}

}  // namespace graspsim::bench
