// Built against an installed graspsim (find_package): loads the installed robot cell with the
// database's block, lifts the block 5 cm above the table, lets it fall on every engine and checks
// that it falls freely, lands where it started, comes to rest and is carried by the table. Exit 0 when all holds.
#include <cmath>
#include <cstdio>

#include "core/io/scene_xml.h"
#include "core/physics/physics_engine.h"
#include "core/sim/simulator.h"

using namespace graspsim;

namespace {

bool check(bool ok, const char* what, double value) {
  std::printf("%s %s: %g\n", ok ? "ok  " : "FAIL", what, value);
  return ok;
}

// Drops the block from `drop` [m] above its resting pose and simulates 1.5 s.
bool dropOn(const std::string& engine, const SceneModelPtr& model, double drop) {
  const int block = model->body("block");
  const int frame = model->bodies[block].frame;
  SimState initial = makeInitialState(*model);
  Pose X_rest = initial.X_W_floating[model->frames[frame].floating];
  Pose X_high = X_rest;
  X_high.translation().z() += drop;
  setFloatingPose(*model, initial, frame, X_high);
  PhysicsConfig config;
  config.engine = engine;
  Simulator sim(model, config, initial);
  // In the air for sqrt(2 drop / g) = 0.10 s: at 0.08 s it has fallen g t^2 / 2.
  const double g = -model->gravity.z(), t_air = 0.08;
  while (sim.time() < t_air - 1e-9 && sim.step()) {
  }
  const double fallen = X_high.translation().z() - sim.bodyStates()[block].X_WB.translation().z();
  while (sim.time() < 1.5 && sim.step()) {
  }
  const BodyState& s = sim.bodyStates()[block];
  double carried = 0;  // [N] vertical force of the table on the block
  for (const Contact& c : sim.contacts())
    if (c.body_a == block || c.body_b == block) carried += (c.body_b == block ? 1 : -1) * c.force_on_b().z();
  const double weight = model->bodies[block].mass.mass * g;
  std::printf("%s:\n", engine.c_str());
  bool ok = check(!sim.failure(), "no simulation failure", sim.failure() ? 1 : 0);
  ok &= check(std::abs(fallen - g * t_air * t_air / 2) < 1e-3, "fell g t^2/2 in 0.08 s, error [m]", fallen - g * t_air * t_air / 2);
  ok &= check(std::abs(s.X_WB.translation().z() - X_rest.translation().z()) < 0.003, "landed at its rest height, error [m]",
              s.X_WB.translation().z() - X_rest.translation().z());
  ok &= check(s.V_WB.linear.norm() < 0.01, "at rest, speed [m/s]", s.V_WB.linear.norm());
  ok &= check(std::abs(carried - weight) < 0.05 * weight, "table carries its weight, force/weight", carried / weight);
  return ok;
}

}  // namespace

int main() {
  try {
    SceneLoadOptions options;
    options.allowed_dirs.push_back(GRASPSIM_ASSET_DIR);
    const SceneModelPtr model = loadScene(std::string(GRASPSIM_ASSET_DIR) + "/scenes/object_block.xml", options);
    std::printf("scene '%s': %zu bodies, %zu joints\n", model->name.c_str(), model->bodies.size(), model->joints.size());
    bool ok = !availableEngines().empty();
    for (const std::string& engine : availableEngines()) ok &= dropOn(engine, model, 0.05);
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
