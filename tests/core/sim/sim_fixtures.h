// Scenes and loops shared by the simulator tests.
#pragma once

#include <string>

#include "core/control/pd_controller.h"
#include "core/io/scene_xml.h"
#include "core/sensors/tactile_array.h"
#include "core/sim/simulator.h"
#include "core/sim/stepping_loop.h"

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
  double control_period;  // [s]

  ControlledRun(SceneModelPtr model, const std::string& engine, double dt = 0.0005, double control_period = 0.001)
      : sim(model, [&] {
          PhysicsConfig c;
          c.engine = engine;
          c.dt = dt;
          return c;
        }()),
        pd(PdController::forDevice(*model, model->device("sdh"), PdGains{}, control_period)),
        tactile(*model),
        control_period(control_period) {
    pd.holdCurrent(sim.state());
  }
  // Runs for `seconds`; stops early on failure. `each_control` is called before efforts are computed.
  template <class F>
  bool run(double seconds, F each_control) {
    SteppingLoop loop(sim, pd, &tactile, LoopTiming{control_period, 0});
    return loop.runSteps(std::lround(seconds / sim.dt()), [&](double) { each_control(); }) != LoopEnd::Failed;
  }
  bool run(double seconds) {
    return run(seconds, [] {});
  }
};

}  // namespace graspsim::testing
