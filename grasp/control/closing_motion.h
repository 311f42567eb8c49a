// The fingers' closing motion without any tactile data: case 1 of the method ("continue the
// approach motion after the touch"), and the part of every other case that eq. 5 does not change.
// Each finger joint's reference advances at the closing speed (distal at distal_ratio of it) but
// never leads the joint by more than its squeeze lead, the angle at which the PD gives the joint
// its share of grip_effort x its effort limit. A joint the object blocks therefore ends up
// squeezing with that torque. The shares come from the hand's own kinematics (the pads' outward
// normals at the start of closing): they cancel the fingers' horizontal net force, so in a
// parallel grip the thumb squeezes twice as hard as each of the two fingers opposite it.
#pragma once

#include <vector>

#include "core/scene/state.h"
#include "grasp/control/hand_interface.h"
#include "grasp/control/tactile_control_params.h"
#include "grasp/planning/hand_model.h"

namespace graspsim {

class ClosingMotion {
 public:
  ClosingMotion(const HandModel& hand, const TactileControlParams& params);

  // The references from the current joints, the shares from the pads' current normals, the squeeze
  // leads from the joints' position gains.
  void start(const HandInterface& hand);
  // One control period of closing for finger i's proximal (and, with `distal`, distal) joint.
  void advance(const SimState& state, double dt, int finger, bool distal);
  // Every finger joint's reference leads the joint by its squeeze lead: a joint that has also come
  // to rest (JointRest, tracked by the caller) is held by what the hand closes on, or by its limit.
  bool allAtLead(const SimState& state) const;
  // The finger joints, proximal and distal of each finger in turn.
  std::vector<int> fingerJoints() const;

  double proximalReference(int finger) const { return q_prox_ref_[finger]; }
  double distalReference(int finger) const { return q_dist_ref_[finger]; }
  void setDistalReference(int finger, double q) { q_dist_ref_[finger] = q; }
  const std::vector<double>& shares() const { return share_; }
  // Commands every finger joint's reference to the hand.
  void command(HandInterface& hand) const;

 private:
  static bool atLead(const SimState& state, int joint, double lead, double ref);

  const HandModel& hand_;
  TactileControlParams p_;
  std::vector<int> proximal_, distal_;
  std::vector<double> share_;                     // [0, 1] per finger, max 1
  std::vector<double> prox_lead_, dist_lead_;     // [rad] squeeze leads
  std::vector<double> q_prox_ref_, q_dist_ref_;   // [rad] references
};

// Squeeze shares lambda_i in [0.05, 1] (max 1) that cancel sum_i lambda_i h_i for unit horizontal
// directions h_i (projected gradient on |sum lambda_i h_i|^2, then scaled so the largest is 1).
std::vector<double> balancedShares(const std::vector<Vec2>& directions);

}  // namespace graspsim
