// A trial directory replayed into its grasp controller, offline (docs/hardware-interfaces.md,
// "Replay"): the scene from scene.xml, the controller's parameters from result.json (or given),
// the recorded control stream from recording.gsrec, fed through ReplayHand and ReplayTactile.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "grasp/control/replay_source.h"
#include "grasp/control/tactile_control_params.h"

namespace graspsim {

struct TrialReplayOptions {
  double tolerance = 1e-9;  // [rad or rad/s] largest deviation that still agrees
  // Control parameters to replay instead of result.json's ("control"), and single overrides on top
  // (name = value, the names of TactileControlParams).
  std::optional<TactileControlParams> control;
  std::vector<std::pair<std::string, double>> set;
  std::vector<std::string> allowed_dirs;  // besides the bundled assets: where scene.xml may include from
};

struct TrialReplay {
  ReplayReport report;
  TactileControlParams control;  // the parameters replayed
  std::string recording;         // its path
};

// InputError naming the file for a directory without result.json, scene.xml or a recording with a
// control stream, or for an unknown parameter name.
TrialReplay replayTrial(const std::string& trial_dir, const TrialReplayOptions& options = {});

}  // namespace graspsim
