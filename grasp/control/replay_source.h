// A recorded trial's control stream as the robot (docs/hardware-interfaces.md, "Replay"): the hand
// reads the recorded joints, the pads the recorded tactile frames, and what the controller
// commands is kept, so a controller can be run offline on recorded data and its commands compared
// with the recorded ones. The recording must carry a control stream (docs/recording-format.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/sim/recording.h"
#include "grasp/control/grasp_controller.h"
#include "grasp/control/hand_interface.h"
#include "grasp/control/tactile_interface.h"

namespace graspsim {

// The hand at one recorded control sample. Joints are matched by name between the recording's
// header and the model (InputError naming `path` for a recorded or commanded joint the model lacks).
class ReplayHand : public HandInterface {
 public:
  ReplayHand(const SceneModel& model, const Recording& rec, const std::string& path);
  // The reading of sample k (forward kinematics of its joints); with `take_targets`, the commanded
  // targets are reset to the sample's recorded ones (the command the controller takes over).
  void load(const ControlSamples& samples, size_t k, bool take_targets);
  const SimState& reading() const override { return state_; }
  double positionGain(int joint) const override;
  void commandJoint(int joint, double q_target, double qd_target) override;
  // The current targets, in the header's commanded-joint order: q [rad], qd [rad/s] per joint.
  const std::vector<double>& targets() const { return targets_; }
  const std::vector<std::string>& commandedNames() const { return header_.joints; }

 private:
  int slotOrThrow(int joint) const;

  const SceneModel& model_;
  std::string path_;  // the recording, for errors
  ControlStreamHeader header_;
  std::vector<int> recorded_joint_;  // (recorded joint) -> model joint
  std::vector<int> commanded_slot_;  // (model joint) -> index in the header's commanded joints, -1
  SimState state_;
  std::vector<double> targets_;      // (ncommanded x 2)
};

// The pads at one recorded control sample, by the model's sensor index (matched by name).
class ReplayTactile : public TactileInterface {
 public:
  ReplayTactile(const SceneModel& model, const Recording& rec, const std::string& path);
  void load(const ControlSamples& samples, size_t k);
  const TactileFrame* frame(int sensor) const override;

 private:
  std::vector<int> slot_;             // (model sensor) -> recorded pad, -1
  std::vector<TactileFrame> frames_;  // (recorded pad)
};

// How the replayed controller's commands compare with the recorded ones.
struct ReplayStep {
  double time = 0;          // [s] of the sample
  double deviation = 0;     // largest |replayed - recorded| over the targets [rad or rad/s]
  int worst = -1;           // commanded joint of that deviation (header order), -1 when none
  GraspPhase phase = GraspPhase::Closing;  // the replayed controller's phase after the update
};
struct ReplayReport {
  std::vector<ReplayStep> steps;  // one per control update (start samples are not compared)
  std::vector<std::string> joints;  // commanded joints, header order
  double tolerance = 0;           // [rad or rad/s]
  double max_deviation = 0;
  size_t worst_step = 0;          // index into steps of max_deviation
  size_t mismatches = 0;          // steps beyond tolerance
  bool agrees() const { return !steps.empty() && mismatches == 0; }
};

// Runs `controller` over every control sample of `rec` (start samples start it, updates update it
// with the header's control period) and compares its targets with the recorded ones.
ReplayReport replayController(GraspController& controller, ReplayHand& hand, ReplayTactile& tactile, const Recording& rec,
                              double tolerance);

}  // namespace graspsim
