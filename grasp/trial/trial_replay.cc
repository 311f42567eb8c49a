#include "grasp/trial/trial_replay.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/io/config_file.h"
#include "core/io/scene_xml.h"
#include "grasp/control/control_json.h"
#include "grasp/planning/hand_model.h"
#include "grasp/results/result_json.h"

namespace graspsim {

namespace fs = std::filesystem;

namespace {

std::string requiredFile(const std::string& dir, const std::string& name) {
  const fs::path p = fs::path(dir) / name;
  if (!fs::exists(p)) throw InputError(SourceLoc{p.string(), 0}, "not found: replay needs a trial directory (" + name + ")");
  return p.string();
}

TactileControlParams recordedParams(const std::string& result_file) {
  return resultFromJson(readConfigFile(result_file, "trial result"), result_file).control;
}

TactileControlParams replayedParams(const std::string& dir, const TrialReplayOptions& options) {
  TactileControlParams p = options.control ? *options.control : recordedParams(requiredFile(dir, "result.json"));
  for (const auto& [name, value] : options.set) controlParam(p, name, "--set " + name) = value;
  p.validate();
  return p;
}

}  // namespace

TrialReplay replayTrial(const std::string& trial_dir, const TrialReplayOptions& options) {
  TrialReplay out;
  out.control = replayedParams(trial_dir, options);
  out.recording = requiredFile(trial_dir, "recording.gsrec");
  SceneLoadOptions load;
  for (const std::string& d : options.allowed_dirs) load.allowed_dirs.push_back(d);
  const SceneModelPtr model = loadScene(requiredFile(trial_dir, "scene.xml"), load);
  const Recording rec = readRecording(out.recording);
  ReplayHand hand(*model, rec, out.recording);
  ReplayTactile tactile(*model, rec, out.recording);
  const HandModel hand_model(model);
  const std::unique_ptr<GraspController> controller = makeGraspController(hand_model, tactile, out.control);
  out.report = replayController(*controller, hand, tactile, rec, options.tolerance);
  return out;
}

}  // namespace graspsim
