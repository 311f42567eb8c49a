// TeleopSession's parts that a reset rebuilds and its arm path, shared by its source files
// (teleop_session.cc, teleop_motion.cc, teleop_recording.cc). Internal to grasp/live.
#pragma once

#include <algorithm>
#include <functional>
#include <memory>
#include <vector>

#include "core/control/pd_controller.h"
#include "core/sensors/tactile_array.h"
#include "core/sim/simulator.h"
#include "core/sim/stepping_loop.h"
#include "grasp/control/grasp_controller.h"
#include "grasp/control/sim_robot.h"
#include "grasp/live/teleop_session.h"

namespace graspsim {

// Everything that a reset rebuilds: the simulator and what steps it and reads it.
struct TeleopSession::Rig {
  Rig(const TeleopScene& s, const TeleopOptions& o, std::function<void()> record)
      : sim(s.model, o.physics, s.start),
        tactile(*s.model),
        sensors(*s.model),
        pd(PdController::forDevice(*s.model, s.hand.device(), PdGains{}, o.control_period)),
        loop(sim, pd, &tactile, LoopTiming{o.control_period, o.record_rate}, std::move(record)),
        hand(sim, pd),
        arm(sim, s.arm, s.flange),
        tactile_io(*s.model, tactile) {
    pd.holdCurrent(sim.state());
    loop.setSensorSampler(&sensors);
  }
  Simulator sim;
  TactileSystem tactile;
  SensorSampler sensors;  // the scene's range and switch sensors, read at their rates
  PdController pd;
  SteppingLoop loop;
  SimHand hand;
  SimArm arm;
  SimTactile tactile_io;
  std::unique_ptr<GraspController> controller;
  bool tactile_controller = false;  // the controller is case 2's (eq. 5 on the pads)
};

// The arm's joint path: IK waypoints joined linearly, `piece_time` apart, from `t0` [s] on.
struct TeleopSession::ArmPath {
  std::vector<VecX> waypoints;
  double piece_time = 1;  // [s]
  double t0 = 0;          // [s] simulated time the path starts
  double duration() const { return piece_time * static_cast<double>(waypoints.size() - 1); }
  void sample(double t, VecX& q, VecX& qd) const {
    const double s = std::clamp((t - t0) / piece_time, 0.0, static_cast<double>(waypoints.size() - 1));
    const size_t i = std::min(static_cast<size_t>(s), waypoints.size() - 1);
    if (i + 1 >= waypoints.size()) {
      q = waypoints.back();
      qd = VecX::Zero(q.size());
      return;
    }
    const double frac = s - static_cast<double>(i);
    q = (1 - frac) * waypoints[i] + frac * waypoints[i + 1];
    qd = (waypoints[i + 1] - waypoints[i]) / piece_time;
  }
};

}  // namespace graspsim
