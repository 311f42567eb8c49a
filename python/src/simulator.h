// graspsim.Simulator: one scene on one engine, stepped by the library's one SteppingLoop (control
// -> PD -> step -> tactile arrays), as `graspsim sim` steps it. Device joints with rigid children
// are held by PD control at their start positions until given targets; kinematic (arm) joints go
// where they are commanded.
#pragma once

#include <map>
#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "core/control/pd_controller.h"
#include "core/sensors/tactile_array.h"
#include "core/sim/simulator.h"
#include "core/sim/stepping_loop.h"
#include "python/src/scene.h"
#include "render/renderer.h"

namespace graspsim::python {

struct SimulatorOptions {
  std::string engine = kCommandDefaultEngine;
  double dt = 0.0005;              // [s] physics step
  double control_period = 0.001;   // [s] PD control period
  std::map<std::string, double> joint_positions;  // initial q by joint name [rad | m]
};

class PySimulator {
 public:
  PySimulator(const Scene& scene, const SimulatorOptions& options);

  // Steps `steps` physics steps (fewer if the simulation fails); the LoopEnd's name.
  std::string step(long steps);
  // Steps for `duration` [s] of simulated time.
  std::string run(double duration);
  // Drives a joint towards q [rad | m] with velocity qd: PD reference for joints with rigid
  // children, a kinematic command otherwise. Kept until changed.
  void setJointTarget(const std::string& joint, double q, double qd);

  Simulator& sim() { return sim_; }
  const Simulator& sim() const { return sim_; }
  const SceneModel& model() const { return *model_; }
  const TactileSystem& tactile() const { return tactile_; }
  // The overhead (or any) camera's view now; the renderer is made on first use.
  render::RenderedImages render(const std::string& camera, int width, int height);

 private:
  SceneModelPtr model_;
  Simulator sim_;
  TactileSystem tactile_;
  PdController pd_;
  SteppingLoop loop_;
  std::unique_ptr<render::Renderer> renderer_;
};

// The Simulator's sensor methods (sensors.cc): tactile arrays and camera images.
void bindSensors(pybind11::class_<PySimulator>& simulator);

}  // namespace graspsim::python
