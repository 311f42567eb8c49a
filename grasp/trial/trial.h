// One grasp trial, the protocol of docs/method.md "Evaluation": robot at home -> camera image ->
// contour -> plan -> robot to the start of the approach -> simulate the approach (arm kinematic
// along its path) -> close with online tactile control until the finger joints stop -> lift
// (10 cm at 5 cm/s), hold 1 s -> evaluate outcome and grasp quality. The phases are in
// trial_phases.h; this strings them together and writes the trial directory.
#pragma once

#include <string>

#include "grasp/results/trial_result.h"
#include "grasp/trial/trial_config.h"

namespace graspsim {

class ApproachMemo;

// Runs the trial, writing into out_dir (created): result.json, plan.json, camera.png, scene.xml,
// recording.gsrec and report.png. Never throws for simulation problems (they are outcomes);
// throws InputError for a bad config or object. With `memo`, the camera image and plan come from
// it when it holds an approach computed from exactly this trial's inputs, and this trial's are
// kept in it otherwise (shared_approach.h): the result is the same either way.
TrialResult runTrial(const TrialConfig& config, const std::string& asset_dir, const std::string& out_dir,
                     ApproachMemo* memo = nullptr);

// The result's identity fields (trial id, object, support, case, control as used, engine, seed,
// friction overrides) for a trial of `config`; outcome `crashed` until the trial says otherwise.
// `config` has its case applied (TrialConfig::applyCase).
TrialResult resultIdentity(const TrialConfig& config);

}  // namespace graspsim
