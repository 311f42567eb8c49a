// Online grasp control from tactile data (docs/method.md, Step 2): close the fingers (distal joints at
// half the proximal speed), stop each finger at first touch until all three touched, then adjust
// the finger tilts alpha_i >= 0 to minimise
//     J(alpha) = b1 F(alpha)^2 + b2 T(alpha)^2 - b3 sum_i z_i alpha_i
// from the tactile arrays only: f_i (total normal force of finger i's pads), r_i (their pressure-
// weighted centroid), z_i (its height) and the pad normal n_i(alpha_i). The controller never sees
// the object's pose or the engine's contacts.
#pragma once

#include <string>
#include <vector>

#include "core/control/pd_controller.h"
#include "core/sensors/tactile_array.h"
#include "grasp/planning/hand_model.h"

namespace graspsim {

struct TactileControlParams {
  double b1 = 0, b2 = 0, b3 = 0;      // objective weights (case 1: 0 0 0; case 2: 0 1 0)
  double closing_speed = 0.5;         // [rad/s] proximal; distal at distal_ratio of it
  double distal_ratio = 0.5;
  double touch_force = 0.2;           // [N] a finger has touched when its pads report this much
  double squeeze_lead = 0.15;         // [rad] how far the reference leads a joint while closing (anti-windup)
  double grip_effort = 0.8;           // fraction of the proximal effort limit the strongest finger squeezes with
  double step_size = 0.02;            // [rad per (N^2 or N^2 m^2)] of the projected gradient step
  double max_alpha_rate = 0.5;        // [rad/s] tilt changes are rate-limited
  double stopped_speed = 0.02;        // [rad/s] joints slower than this count as stopped
  double stopped_time = 0.15;         // [s] all finger joints stopped this long: grasp done
  double timeout = 4.0;               // [s] closing + control give up after this
  void validate() const;
};

enum class GraspPhase { Closing, WaitingForOthers, Controlling, Done, TimedOut };
const char* graspPhaseName(GraspPhase p);

class TactileGraspController {
 public:
  TactileGraspController(const HandModel& hand, const TactileSystem& tactile, TactileControlParams params);

  // Start closing from the current state (phi and the approach's pre-shape as they are).
  void start(const SimState& state);
  // One control period: reads tactile frames, sets PD references. dt: the control period.
  void update(const SimState& state, double dt, PdController& pd);
  GraspPhase phase() const { return phase_; }
  bool finished() const { return phase_ == GraspPhase::Done || phase_ == GraspPhase::TimedOut; }

  // What the controller saw in its last update (for recordings and reports).
  struct Estimate {
    std::vector<double> force;   // f_i [N]
    std::vector<Vec3> centroid;  // r_i in the world [m]
    std::vector<Vec3> normal;    // n_i in the world (pad outward normal)
    std::vector<double> alpha;   // alpha_i [rad]
    double F = 0, T = 0, J = 0;
  };
  const Estimate& estimate() const { return estimate_; }

 private:
  void readTactile(const SimState& state);
  // The two active phases of update(): closing until all fingers touch, then control.
  void updateClosing(const SimState& state, double dt);
  void updateControlling(const SimState& state, double dt, const PdController& pd);
  // F, T and J of the objective into estimate_ (and the torque vector); returns the centre R.
  Vec3 updateObjective();
  // Finger i's distal reference after one projected gradient step on its tilt.
  double tiltStep(const SimState& state, int i, const Vec3& R, double dt) const;
  // Squeeze shares lambda_i in [0, 1] (max 1) that cancel the horizontal net force of the fingers'
  // pad normals as the tactile arrays see them: a parallel grip's thumb pushes twice as hard.
  std::vector<double> balancedShares() const;
  double fingerTilt(const SimState& state, int finger) const;

  const HandModel& hand_;
  const TactileSystem& tactile_;
  TactileControlParams p_;
  GraspPhase phase_ = GraspPhase::Closing;
  std::vector<int> proximal_, distal_;
  std::vector<std::vector<const TactileArray*>> pads_;  // per finger
  std::vector<bool> touched_;
  std::vector<double> q_prox_ref_, q_dist_ref_;
  double elapsed_ = 0, stopped_for_ = 0;
  Estimate estimate_;
  Vec3 estimate_torque_ = Vec3::Zero();  // [N m] the net tactile torque vector T of the last objective
};

}  // namespace graspsim
