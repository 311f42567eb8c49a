// graspsim replay TRIAL_DIR [--set NAME=VALUE]... [--tolerance T] [--steps]: feeds a recorded
// trial's control stream (joint readings, tactile frames) into its grasp controller offline and
// compares the commands the controller gives with the recorded ones (docs/hardware-interfaces.md,
// "Replay"). Exit 0 when every command agrees within the tolerance, 1 when one does not.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "core/common/error.h"
#include "grasp/trial/trial_replay.h"

namespace graspsim::cli {

namespace {

struct ReplayArgs {
  std::string dir;
  std::vector<std::string> set, allowed_dirs;
  double tolerance = 1e-9;  // [rad or rad/s]
  bool steps = false;
};

std::vector<std::pair<std::string, double>> parseParameterSets(const std::vector<std::string>& items) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& item : items) out.push_back(parseNameValue(item, "--set", "NAME=VALUE (a control parameter)"));
  return out;
}

// Every control step with --steps, else the worst step of each 0.1 s of control time.
void printSteps(const ReplayReport& r, bool every_step) {
  constexpr double kWindow = 0.1;  // [s]
  std::printf("%10s  %-20s  %-26s  %s\n", "t [s]", "phase", "worst joint", "deviation");
  size_t k = 0;
  while (k < r.steps.size()) {
    size_t worst = k, end = k + 1;
    if (!every_step)
      for (; end < r.steps.size() && r.steps[end].time < r.steps[k].time + kWindow - 1e-12; ++end)
        if (r.steps[end].deviation > r.steps[worst].deviation) worst = end;
    const ReplayStep& s = r.steps[worst];
    const std::string joint = s.worst >= 0 ? r.joints[s.worst] : "-";
    std::printf("%10.4f  %-20s  %-26s  %.3g%s\n", s.time, graspPhaseName(s.phase), joint.c_str(), s.deviation,
                s.deviation > r.tolerance ? "  MISMATCH" : "");
    k = end;
  }
}

int runReplay(const ReplayArgs& a) {
  TrialReplayOptions options;
  options.tolerance = a.tolerance;
  options.set = parseParameterSets(a.set);
  options.allowed_dirs = a.allowed_dirs;
  options.allowed_dirs.push_back(assetDir());
  const TrialReplay replay = replayTrial(a.dir, options);
  const ReplayReport& r = replay.report;
  std::cout << "replay of " << replay.recording << ": " << r.steps.size() << " control updates against the recorded commands of "
            << r.joints.size() << " joints\n";
  if (r.steps.empty()) {
    std::cout << "no control updates recorded (the trial ended before its grasp controller ran): nothing to compare\n";
    return 1;
  }
  printSteps(r, a.steps);
  const ReplayStep& worst = r.steps[r.worst_step];
  std::printf("max deviation %.3g (rad or rad/s) at t = %.4f s (%s); %zu of %zu updates beyond the tolerance %.3g: %s\n",
              r.max_deviation, worst.time, worst.worst >= 0 ? r.joints[worst.worst].c_str() : "-", r.mismatches,
              r.steps.size(), r.tolerance, r.agrees() ? "the controller reproduces the recorded commands" : "MISMATCH");
  return r.agrees() ? 0 : 1;
}

}  // namespace

Runner addReplayCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("replay", "Feed a recorded trial's control stream (joint readings, tactile frames) into its grasp "
                                           "controller offline and compare its commands with the recorded ones; exit 1 on a "
                                           "mismatch beyond the tolerance (docs/hardware-interfaces.md)");
  auto o = std::make_shared<ReplayArgs>();
  cmd->add_option("TRIAL_DIR", o->dir, "Trial directory (result.json, scene.xml, recording.gsrec)")->required();
  cmd->add_option("--set", o->set, "Control parameter to replay with instead of result.json's, NAME=VALUE (repeatable)");
  cmd->add_option("--tolerance", o->tolerance, "Largest deviation of a command that still agrees [rad or rad/s]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--steps", o->steps, "Print every control update (default: the worst of each 0.1 s)");
  addAllowPathOption(cmd, o->allowed_dirs);
  return [o] { return runReplay(*o); };
}

}  // namespace graspsim::cli
