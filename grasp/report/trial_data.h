// A trial directory read for a report, tolerantly: each part (result.json, plan.json, camera.png,
// recording.gsrec) is either loaded or absent with a one-line reason, which the report shows in
// place of the panels that need it. Plain C++ (no GL, no ImGui); the layout of a trial directory
// is described in grasp/report/README.md.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/sim/recording.h"
#include "grasp/results/trial_result.h"
#include "render/image.h"

namespace graspsim::report {

struct TrialData {
  std::string dir;
  std::optional<TrialResult> result;  // result.json (grasp/results/result_json.h reads it)
  nlohmann::json plan;                // plan.json, or null (the planner's own JSON format)
  render::ImageRGB8 camera;           // camera.png, or empty
  std::optional<Recording> recording;
  // Why a part is missing ("" when it loaded), e.g. "no plan.json" or "plan.json: malformed JSON ...".
  std::string result_note, plan_note, camera_note, recording_note;
};

// Reads what is there. A missing directory, or one holding none of the four files, is an
// InputError naming it. A file that exists but cannot be read is an InputError naming the file
// when `strict` (the command line), otherwise a note (reports written by running campaigns).
// `recording`, when given, stands for recording.gsrec (a trial handing over what it has just
// written); the file is then not read.
TrialData loadTrialData(const std::string& dir, bool strict, std::optional<Recording> recording = std::nullopt);

// A moment the report shows in detail (3D snapshot, tactile heatmaps).
struct ReportInstant {
  std::string key;    // "first_touch", "grasp", "after_lift"
  std::string label;  // "first touch", ...
  double time = 0;    // [s] from result.json's instants (-1 there = never reached), or estimated
  int frame = -1;     // frameAtOrAfter(time); -1 without a recording
  bool estimated = false;  // not in result.json: derived from the tactile forces (see .cc)
};

// First touch, grasp and after lift, in that order; only those known or estimable.
std::vector<ReportInstant> reportInstants(const TrialData& data);

// The first frame at or after `t` (the event has happened in it), else the last one; -1 for an
// empty recording.
int frameAtOrAfter(const Recording& recording, double t);

// Sum of every pad's total normal force [N] in a frame.
double totalTactileForce(const RecordedFrame& frame);

// Readers for the two JSON formats the report reads besides results: plan.json and the recording
// header's meta. A finite number / a string (or integer, as text) at a key, or nothing.
std::optional<double> jsonNumber(const nlohmann::json& object, const char* key);
std::optional<std::string> jsonString(const nlohmann::json& object, const char* key);
// [x, y] as a pair, or nothing when not two numbers.
std::optional<std::pair<double, double>> jsonPoint(const nlohmann::json& value);

}  // namespace graspsim::report
