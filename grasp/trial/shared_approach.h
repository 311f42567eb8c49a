// Trials that differ only in how they grasp (control case or weights, engine, physics, timings)
// see the same camera image and plan the same approach: perception and planning read the object,
// its support mode and placement, the seed and the planner's settings, never the controller or the
// engine. A campaign runs such trials one after another in one worker process
// (grasp/campaign/campaign.cc), and the process perceives and plans once for them: ApproachMemo
// keeps the last few approaches with everything each was computed from (a search's evaluations
// run the same trials again in the same worker), and a later trial takes one only when all of
// that is equal, so its camera.png, plan.json and result are what it would have
// computed itself, byte for byte (docs/campaign-format.md, "Trials that share an approach"). Only
// its wall clock differs: perception and planning take none of its time, which leaves that much
// more of its wall_timeout to the simulation.
#pragma once

#include <deque>
#include <optional>
#include <string>

#include "core/scene/state.h"
#include "grasp/planning/approach_planner.h"
#include "grasp/trial/trial_config.h"

namespace graspsim {

struct TrialSetup;

// The trial's fields that perception and planning read (object, support, placement, seed, planner
// settings), as one string: trials with equal strings get the same approach. Used by the
// campaign to put them next to each other on one worker.
std::string approachSharingKey(const TrialConfig& cfg);

// Everything an approach was computed from in this process: approachSharingKey, the asset
// directory, the planner settings as resolved for the trial (database heights filled in), and the
// home state's every bit (the object's support pose, the arm and hand at home).
std::string approachInputs(const TrialConfig& cfg, const std::string& asset_dir, const TrialSetup& setup,
                           const SimState& home);

// What planning gave, and the files perception and planning wrote (camera.png, plan.json).
struct SharedApproach {
  PlanResult plan;
  std::string camera_png, plan_json;  // the files' exact bytes
};

// The last few approaches a process computed, for later trials with the same inputs: a campaign
// runs the trials sharing one next to each other, a search runs the same trials again in every
// evaluation (only the controller differs), one worker process after another.
class ApproachMemo {
 public:
  // At most this many approaches, and this many bytes of their files, are kept (the oldest go).
  static constexpr size_t kMaxKept = 16;
  static constexpr size_t kMaxKeptFileBytes = 32u << 20;

  // The approach computed from exactly `inputs` (approachInputs), or null.
  const SharedApproach* find(const std::string& inputs) const;
  // Keeps the approach just computed in `trial_dir` from `inputs`, reading back its files; keeps
  // nothing (and a later trial computes its own) when they cannot be read back whole.
  void keep(std::string inputs, const PlanResult& plan, const std::string& trial_dir);
  // Writes a kept approach's files into another trial's directory.
  static void writeFiles(const SharedApproach& approach, const std::string& trial_dir);
  size_t size() const { return kept_.size(); }

 private:
  struct Kept {
    std::string inputs;
    SharedApproach approach;
  };
  std::deque<Kept> kept_;  // newest first
  size_t file_bytes_ = 0;  // of the kept approaches' camera.png and plan.json
};

}  // namespace graspsim
