// The experiment campaign (the main job): objects x support modes x control cases (x seeds), each
// a full trial, run on several workers; results appended and flushed per trial so nothing finished
// is lost, resumable, and summarised the way the seed reports its results.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/strict_json.h"
#include "grasp/campaign/campaign_shard.h"
#include "grasp/results/trial_result.h"
#include "grasp/trial/trial.h"

namespace graspsim {

class TrialWorker;

struct CampaignConfig {
  std::string name = "default";
  std::vector<std::string> objects;  // empty: the whole database
  std::vector<int> supports = {0, 1, 2};
  std::vector<int> cases = {1, 2};   // 1, 2: the seed's cases; 0: the weights b1 b2 b3 of `control`
  std::vector<uint64_t> seeds = {1};
  PlacementSampling placements;      // `placements`: how many per object, support and case, and where
  // `engine: E`, or `engines: [A, B, ...]` to run every trial on each (engines side by side,
  // docs/engine-comparison.md); at least one, none twice.
  std::vector<std::string> engines = {"bullet"};
  nlohmann::json trial = nlohmann::json::object();    // TrialConfig overrides (documented keys)
  nlohmann::json planner = nlohmann::json::object();  // PlannerConfig overrides
  nlohmann::json control = nlohmann::json::object();  // TactileControlParams overrides (all cases)
  bool write_reports = true;
  // `recordings`: each trial's recording.gsrec (also as recordings/<id>.gsrec), ~7 MB a trial.
  bool write_recordings = true;
};

// Reads a campaign file (JSON, or YAML for .yaml/.yml; docs/campaign-format.md); unknown keys
// and bad values are InputErrors naming the file and field.
CampaignConfig loadCampaign(const std::string& path);
CampaignConfig campaignFromJson(const nlohmann::json& j, const FieldPath& where);
// The campaign fields in `r` over `defaults` (e.g. a search file's `campaign` object), validated.
CampaignConfig readCampaign(FieldReader& r, CampaignConfig defaults);
// Ranges and combinations, and the trial / planner / control overrides as their readers see them.
void validateCampaign(const CampaignConfig& c, const FieldPath& where);
nlohmann::json campaignToJson(const CampaignConfig& c);
// "ode", or "bullet+ode" for several engines: how messages name the campaign's engines.
std::string enginesLabel(const CampaignConfig& c);

struct PlannedTrial {
  std::string id;
  TrialConfig config;
};
std::vector<PlannedTrial> planTrials(const CampaignConfig& c, const std::string& asset_dir);

struct CampaignOptions {
  int jobs = 2;
  bool resume = false;
  bool progress = true;  // one line per finished trial on stderr
  // [s] the watchdog: a trial's worker process still running after this long is killed and the
  // trial recorded as `timeout` (planning, settling, rendering included). 0: the trial's
  // wall_timeout plus two minutes.
  double trial_timeout = 0;
  // Only this share of the planned trials (campaign_shard.h); the manifest records it, and --resume
  // must name the same shard. None: every trial.
  std::optional<CampaignShard> shard;
  // Observers (e.g. the live viewer), called on the workers' threads; they must be cheap.
  // on_trial_start: when the trial's worker starts, or, with on_frame set, at the trial's first
  // frame (its scene.xml is written by then).
  std::function<void(const std::string& trial_id)> on_trial_start;
  std::function<void(const std::string& trial_id, const RecordedFrame& frame)> on_frame;
  std::function<void(const TrialResult& result)> on_trial_end;
  // A worker the caller keeps from one campaign to the next (a search's evaluations): the trials
  // run in it, on the calling thread, so its process and what that process remembers (its warm
  // renderer, the approaches it planned: grasp/trial/shared_approach.h) carry over. Needs jobs 1,
  // and the worker used only on the calling thread. Null: the campaign starts its own.
  TrialWorker* worker = nullptr;
};

struct CampaignSummary {
  int planned = 0, finished = 0, successes = 0;  // of this run's trials (its shard's, when sharded)
};

// Runs (or resumes) the campaign into out_dir, each trial in a worker process
// (grasp/campaign/trial_worker.h), with out_dir locked for the whole run (DirectoryLock). Throws
// InputError for bad configs, when out_dir is in use by another run, or holds another campaign's
// results and --resume was not given; StorageError when a write fails (the run stops; every
// finished trial is kept and no summary is written over the last good one).
CampaignSummary runCampaign(const CampaignConfig& config, const std::string& asset_dir, const std::string& out_dir,
                            const CampaignOptions& options);

// summary.json, summary.md, summary.png and index.html from results.jsonl (idempotent;
// grasp/campaign/summary_*.cc, one file per output).
void writeCampaignSummary(const std::string& out_dir);

}  // namespace graspsim
