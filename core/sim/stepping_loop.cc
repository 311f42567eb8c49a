#include "core/sim/stepping_loop.h"

#include <algorithm>
#include <cmath>

namespace graspsim {

namespace {

// Simulated time is a running sum of dt; this much slack keeps "duration elapsed" from taking
// one step too many on the sum's rounding.
constexpr double kTimeSlack = 1e-12;  // [s]

}  // namespace

SteppingLoop::SteppingLoop(Simulator& sim, PdController& pd, TactileSystem* tactile, const LoopTiming& timing,
                           std::function<void()> record)
    : sim_(sim), pd_(pd), tactile_(tactile), record_(std::move(record)) {
  control_every_ = std::max(1L, std::lround(timing.control_period / sim.dt()));
  if (timing.record_rate > 0 && record_) record_every_ = std::max(1L, std::lround(1.0 / (timing.record_rate * sim.dt())));
}

bool SteppingLoop::stepOnce(const Control& control, double t_phase, const Check& done, LoopEnd& end) {
  if (sim_.stepCount() % control_every_ == 0) {
    if (control) control(t_phase);
    sim_.jointEfforts().setZero();
    pd_.computeEfforts(sim_.state(), sim_.jointEfforts());
  }
  const bool free = free_steps_ > 0;
  if (free) --free_steps_;
  const bool ok = free ? sim_.stepWithoutDynamics() : sim_.step();
  if (tactile_) tactile_->update(sim_.state(), sim_.contacts(), sim_.dt());
  if (sensors_) sensors_->update(sim_.state(), sim_.contacts(), sim_.time());
  if (record_ && (!ok || (record_every_ > 0 && sim_.stepCount() % record_every_ == 0))) record_();
  if (!ok) {
    end = LoopEnd::Failed;
    return false;
  }
  if (stop_ && stop_()) {
    end = LoopEnd::Stopped;
    return false;
  }
  if (observer_) observer_();
  if (done && done()) {
    end = LoopEnd::Done;
    return false;
  }
  return true;
}

LoopEnd SteppingLoop::run(double duration, const Control& control, const Check& done) {
  const double t0 = sim_.time();
  LoopEnd end = LoopEnd::Elapsed;
  while (sim_.time() - t0 < duration - kTimeSlack)
    if (!stepOnce(control, sim_.time() - t0, done, end)) return end;
  return end;
}

LoopEnd SteppingLoop::runSteps(long steps, const Control& control, const Check& done) {
  const double t0 = sim_.time();
  LoopEnd end = LoopEnd::Elapsed;
  for (long i = 0; i < steps; ++i)
    if (!stepOnce(control, sim_.time() - t0, done, end)) return end;
  return end;
}

}  // namespace graspsim
