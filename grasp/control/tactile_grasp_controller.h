// Online grasp control from tactile data (docs/method.md, Step 2), for objectives with a weight
// (case 2: b2 = 1, or case 0): the fingers close with the same ClosingMotion as case 1, and once
// all three have touched, each distal joint follows a projected gradient step on its tilt
// alpha_i >= 0 that minimises eq. 5,
//     J(alpha) = b1 F(alpha)^2 + b2 T(alpha)^2 - b3 sum_i z_i alpha_i,
// from the tactile arrays only: f_i (total normal force of finger i's pads), r_i (their pressure-
// weighted centroid), z_i (its height) and the pad normal n_i(alpha_i). The proximal joints keep
// the closing motion's squeeze. It never sees the object's pose or the engine's contacts.
// Construct it through makeGraspController (grasp_controller.h).
#pragma once

#include <vector>

#include "grasp/control/closing_motion.h"
#include "grasp/control/grasp_controller.h"
#include "grasp/control/joint_rest.h"

namespace graspsim {

class TactileGraspController : public GraspController {
 public:
  TactileGraspController(const HandModel& hand, const TactileInterface& tactile, TactileControlParams params);

  void start(const HandInterface& hand) override;
  void update(HandInterface& hand, double dt) override;
  GraspPhase phase() const override { return phase_; }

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
  // Closing until all fingers touch (every joint on the closing motion).
  void updateClosing(const SimState& state, double dt);
  // Eq. 5 on the distal joints, the closing motion's squeeze on the proximal ones.
  void updateControlling(const SimState& state, double dt);
  // F, T and J of the objective into estimate_ (and the torque vector); returns the centre R.
  Vec3 updateObjective();
  // Finger i's distal reference after one projected gradient step on its tilt.
  double tiltStep(const SimState& state, int i, const Vec3& R, double dt) const;
  double fingerTilt(const SimState& state, int finger) const;

  const HandModel& hand_;
  const TactileInterface& tactile_;
  TactileControlParams p_;
  ClosingMotion motion_;
  JointRest rest_;  // the finger joints
  GraspPhase phase_ = GraspPhase::Closing;
  std::vector<int> distal_;
  std::vector<std::vector<int>> pads_;  // sensor indices per finger
  std::vector<bool> touched_;
  double elapsed_ = 0;  // [s]
  Estimate estimate_;
  Vec3 estimate_torque_ = Vec3::Zero();  // [N m] the net tactile torque vector T of the last objective
};

}  // namespace graspsim
