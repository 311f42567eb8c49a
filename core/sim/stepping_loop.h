// The one control -> step -> sensors -> record loop, shared by trials, `graspsim sim` and the
// tests. Every control period the caller's control runs, then the PD controller turns its
// references into joint efforts; after every physics step the tactile arrays are updated, a
// frame is recorded at the record rate (and always on a failure), and the caller may end the run.
#pragma once

#include <functional>

#include "core/control/pd_controller.h"
#include "core/sensors/sensor_sampler.h"
#include "core/sensors/tactile_array.h"
#include "core/sim/simulator.h"

namespace graspsim {

enum class LoopEnd {
  Elapsed,  // the duration (or step count) ran out
  Done,     // the caller's done() said so
  Failed,   // the simulation blew up (Simulator::failure() says how)
  Stopped,  // the stop check said so (e.g. a wall-clock limit)
};

struct LoopTiming {
  double control_period = 0.001;  // [s] control and PD run every this (rounded to whole steps)
  double record_rate = 0;         // [Hz] frames recorded per simulated second; 0 = none
};

class SteppingLoop {
 public:
  using Control = std::function<void(double t_phase)>;  // t_phase [s]: since the run began
  using Check = std::function<bool()>;

  // `tactile` may be null (no tactile arrays); `record` is called for each frame to record.
  SteppingLoop(Simulator& sim, PdController& pd, TactileSystem* tactile, const LoopTiming& timing,
               std::function<void()> record = {});

  // Checked after every step: true ends the run as Stopped (after the step's frame is recorded).
  void setStopCheck(Check stop) { stop_ = std::move(stop); }
  // Reads `sensors` (may be null) after every step at their own rates; captureFrame takes the samples.
  void setSensorSampler(SensorSampler* sensors) { sensors_ = sensors; }
  // Called after every successful step, before done() (e.g. to note the first touch).
  void setStepObserver(std::function<void()> observer) { observer_ = std::move(observer); }

  // Steps until `duration` [s] of simulated time has passed since the call, or done() is true.
  LoopEnd run(double duration, const Control& control, const Check& done = {});
  // Exactly `steps` steps, or fewer when done() is true.
  LoopEnd runSteps(long steps, const Control& control, const Check& done = {});
  // The next `steps` steps (of whatever run comes) advance without the physics
  // (Simulator::stepWithoutDynamics): control, PD, tactile arrays (seeing no contacts), recording
  // and checks run at their usual steps, so only the engine's work is left out. For the part of a
  // motion the caller knows to be free of contacts.
  void skipDynamicsFor(long steps) { free_steps_ = steps; }

  long controlEvery() const { return control_every_; }
  // Whether the step just taken was recorded (by the record rate).
  bool recordedLastStep() const { return record_every_ > 0 && sim_.stepCount() % record_every_ == 0; }
  double controlPeriod() const { return control_every_ * sim_.dt(); }  // [s] as rounded

 private:
  // One step with its control, sensors and recording; a LoopEnd when the run must end.
  bool stepOnce(const Control& control, double t_phase, const Check& done, LoopEnd& end);

  Simulator& sim_;
  PdController& pd_;
  TactileSystem* tactile_;
  SensorSampler* sensors_ = nullptr;
  std::function<void()> record_;
  Check stop_;
  std::function<void()> observer_;
  long control_every_ = 1;
  long record_every_ = 0;  // 0: never
  long free_steps_ = 0;    // steps still to take without the physics (skipDynamicsFor)
};

}  // namespace graspsim
