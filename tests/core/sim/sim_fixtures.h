// Scenes and loops shared by the simulator tests.
#pragma once

#include <string>

#include "core/control/pd_controller.h"
#include "core/io/scene_xml.h"
#include "core/sensors/tactile_array.h"
#include "core/sim/simulator.h"

namespace graspsim::testing {

inline std::string assetDir() { return GRASPSIM_ASSET_DIR; }

// The SDH alone, palm down on a kinematic mount 0.30 m above a table, with whatever `extra` adds.
inline std::string handScene(const std::string& extra) {
  return "<graspsim>\n"
         "<body name='table' kind='fixed' material='wood'><geom type='box' size='0.6 0.6 0.04' pos='0 0 -0.02'/></body>\n"
         "<frame name='mount' pos='0 0 0.30' rpy='3.14159265358979 0 0'/>\n"
         "<include file='" + assetDir() + "/robots/sdh.xml' parent='mount'/>\n" + extra + "\n</graspsim>\n";
}

// Steps with PD control of every driven joint at `control_period`, tactile updated each step.
struct ControlledRun {
  Simulator sim;
  PdController pd;
  TactileSystem tactile;
  long control_every;

  ControlledRun(SceneModelPtr model, const std::string& engine, double dt = 0.0005, double control_period = 0.001)
      : sim(model, [&] {
          PhysicsConfig c;
          c.engine = engine;
          c.dt = dt;
          return c;
        }()),
        pd(PdController::forDevice(*model, model->device("sdh"), PdGains{}, control_period)),
        tactile(*model),
        control_every(std::max(1L, std::lround(control_period / dt))) {
    pd.holdCurrent(sim.state());
  }
  // Runs for `seconds`; stops early on failure. `each_control` is called before efforts are computed.
  template <class F>
  bool run(double seconds, F each_control) {
    const long steps = std::lround(seconds / sim.dt());
    for (long i = 0; i < steps; ++i) {
      if (sim.stepCount() % control_every == 0) {
        each_control();
        sim.jointEfforts().setZero();
        pd.computeEfforts(sim.state(), sim.jointEfforts());
      }
      if (!sim.step()) return false;
      tactile.update(sim.state(), sim.contacts(), sim.dt());
    }
    return true;
  }
  bool run(double seconds) {
    return run(seconds, [] {});
  }
};

}  // namespace graspsim::testing
