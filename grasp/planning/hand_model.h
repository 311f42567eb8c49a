// The three-fingered hand as the planner sees it: where each finger is and how it closes, for a
// hand pointing straight down at yaw theta with knuckle angle phi. Everything is derived from the
// SceneModel by forward kinematics (no hand-coded SDH numbers), so a modified hand file plans
// correctly.
//
// Frames: the hand-down pose H(x, y, z, theta) puts the palm frame at (x, y, z) with its z axis
// pointing down (-world z) and rotated by theta about the vertical.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/scene/model.h"
#include "core/scene/state.h"
#include "grasp/planning/contour.h"

namespace graspsim {

struct FingerNames {
  std::string proximal_joint, distal_joint, distal_pad;  // pad: a tactile sensor on the distal link
};

struct HandNames {
  std::string device = "sdh";
  std::string palm = "sdh_palm";
  std::string knuckle = "sdh_knuckle";
  std::vector<FingerNames> fingers = {
      {"sdh_f1_proximal_joint", "sdh_f1_distal_joint", "sdh_f1_distal_pad"},
      {"sdh_f2_proximal_joint", "sdh_f2_distal_joint", "sdh_f2_distal_pad"},
      {"sdh_thumb_proximal_joint", "sdh_thumb_distal_joint", "sdh_thumb_distal_pad"}};
};

// How the fingers close in the plan: from the pre-shape (proximal b_open, distal -b_open so the
// distal link hangs vertically), proximal by +s and distal by +s * distal_ratio (docs/method.md, Step 2:
// distal joints at half the proximal speed).
struct ClosingConfig {
  double b_open = -0.7;         // [rad] proximal pre-shape (negative opens outwards): wide, so the
                                // proximal links stay clear of tall objects while the tips close
  double distal_ratio = 0.5;
  double s_max = 1.9;           // [rad] how far the proximal joint may close from b_open
  double touch_along_pad = 0.052;  // [m] along the distal link from its joint: the planned touch point
};

// One finger's closing geometry at a given hand pose, in the table plane.
struct FingerPath {
  Vec2 open_point;   // where the touch point is in the pre-shape, projected on the table
  Vec2 direction;    // unit closing direction in the table plane
};

class HandModel {
 public:
  HandModel(SceneModelPtr model, HandNames names = {}, ClosingConfig closing = {});

  const SceneModel& model() const { return *model_; }
  int numFingers() const { return static_cast<int>(fingers_.size()); }
  const ClosingConfig& closing() const { return closing_; }
  int device() const { return device_; }
  int palmFrame() const { return palm_frame_; }
  int knuckleJoint() const { return knuckle_; }
  int proximalJoint(int finger) const { return fingers_[finger].proximal; }
  int distalJoint(int finger) const { return fingers_[finger].distal; }
  int distalFrame(int finger) const { return fingers_[finger].distal_frame; }
  // Tactile sensors on the finger's links (proximal and distal pads).
  std::vector<int> fingerPads(int finger) const;

  // Pose of the palm frame for the hand-down approach.
  static Pose handDownPose(double x, double y, double z, double theta);
  // Palm height that puts the planned touch point of the open fingers at height h_touch.
  double palmHeightForTouch(double h_touch) const;

  // Finger paths at the hand pose (palm height does not change them in the pre-shape).
  std::vector<FingerPath> fingerPaths(double x, double y, double theta, double phi) const;

  // Joint configuration of the hand (device dofs order) with knuckle phi and closing s_i per finger.
  void setHandJoints(SimState& state, double phi, const std::vector<double>& s) const;
  // Closing parameter s at which finger i's touch point has moved `travel` [m] along its path,
  // for the hand at height z (bisection on forward kinematics; NaN if beyond s_max).
  double closingForTravel(SimState& scratch, const Pose& X_W_palm, double phi, int finger, double travel) const;
  // Forward kinematics with the palm frame imposed at X_W_palm (the arm is ignored: frames below
  // the palm move rigidly with it). Hand joints come from the state.
  void placeHand(SimState& state, const Pose& X_W_palm) const;
  // World position of finger i's planned touch point in a state (forward kinematics current).
  Vec3 touchPoint(const SimState& state, int finger) const;

 private:
  SceneModelPtr model_;
  HandNames names_;
  ClosingConfig closing_;
  int device_ = -1, palm_frame_ = -1, knuckle_ = -1;
  struct Finger {
    int proximal = -1, distal = -1, distal_frame = -1;
    Vec3 pad_normal_D = Vec3::UnitX();  // pad outward normal in the distal link frame
    Vec3 pad_origin_D = Vec3::Zero();
    std::vector<int> chain;  // the frames from the root to distal_frame, parents first
  };
  // Forward kinematics of the whole scene, then the frames at or below the palm moved rigidly so
  // the palm is at X_W_palm.
  void placeWholeHand(SimState& s, const Pose& X_W_palm) const;
  // The same for one finger's distal frame alone, at a fraction of the cost: the same products,
  // so the same bits. The frames on the way to it hold their un-rebased poses afterwards and every
  // other frame keeps what it had, so a whole placement must follow before they are read.
  void placeFingerTip(SimState& s, const Pose& X_W_palm, const Finger& finger) const;

  std::vector<Finger> fingers_;
  std::vector<int> below_palm_;  // the palm frame and every frame whose chain reaches it
  SimState reference_;  // the model's initial state, reused as scratch template
};

}  // namespace graspsim
