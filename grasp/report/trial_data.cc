#include "grasp/report/trial_data.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/common/error.h"
#include "grasp/results/result_json.h"
#include "render/png_io.h"

namespace graspsim::report {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// Below this total pad force [N] a hand counts as not touching: the tactile model's Gaussian
// spread and low-pass leave tiny tails, and a real SDH pad reads noise of this order.
constexpr double kTouchForce = 0.05;
// The grasp instant: the total pad force first reaches this fraction of its maximum.
constexpr double kGraspForceFraction = 0.9;

// Sets `note` and returns false when the part cannot be used; throws instead when strict.
template <class Load>
bool loadPart(const fs::path& path, bool strict, std::string& note, Load load) {
  const std::string name = path.filename().string();
  if (!fs::exists(path)) {
    note = "no " + name;
    return false;
  }
  try {
    load(path.string());
    return true;
  } catch (const std::exception& e) {
    if (strict) {
      if (dynamic_cast<const InputError*>(&e)) throw;
      throw InputError(SourceLoc{path.string(), 0}, e.what());
    }
    note = name + ": " + e.what();
    return false;
  }
}

json readJsonObject(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(SourceLoc{path, 0}, "cannot open");
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    throw InputError(SourceLoc{path, 0}, std::string("malformed JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(SourceLoc{path, 0}, "expected a JSON object");
  return j;
}

}  // namespace

TrialData loadTrialData(const std::string& dir, bool strict, std::optional<Recording> recording) {
  if (!fs::is_directory(dir)) throw InputError(SourceLoc{dir, 0}, "trial directory does not exist");
  const fs::path d(dir);
  const char* files[] = {"result.json", "plan.json", "camera.png", "recording.gsrec"};
  if (std::none_of(std::begin(files), std::end(files), [&](const char* f) { return fs::exists(d / f); }))
    throw InputError(SourceLoc{dir, 0}, "not a trial directory: none of result.json, plan.json, camera.png, "
                                        "recording.gsrec is there");
  TrialData data;
  data.dir = dir;
  loadPart(d / "result.json", strict, data.result_note,
           [&](const std::string& p) { data.result = resultFromJson(readJsonObject(p), p); });
  loadPart(d / "plan.json", strict, data.plan_note, [&](const std::string& p) { data.plan = readJsonObject(p); });
  loadPart(d / "camera.png", strict, data.camera_note, [&](const std::string& p) { data.camera = render::readPng(p); });
  if (recording)
    data.recording = std::move(recording);
  else
    loadPart(d / "recording.gsrec", strict, data.recording_note,
             [&](const std::string& p) { data.recording = readRecording(p); });
  if (data.recording && data.recording->frames.empty()) {
    data.recording.reset();
    data.recording_note = "recording.gsrec holds no frames";
  }
  return data;
}

int frameAtOrAfter(const Recording& recording, double t) {
  const auto& f = recording.frames;
  if (f.empty()) return -1;
  // Frame times are written with the step's rounding; 1 us of slack keeps "at" an exact match.
  const auto it = std::lower_bound(f.begin(), f.end(), t - 1e-6,
                                   [](const RecordedFrame& a, double x) { return a.time < x; });
  return it == f.end() ? static_cast<int>(f.size()) - 1 : static_cast<int>(it - f.begin());
}

double totalTactileForce(const RecordedFrame& frame) {
  double sum = 0;
  for (double f : frame.tactile_force) sum += f;
  return sum;
}

namespace {

// Instants estimated from the recording's pad forces, for where result.json gives no time.
struct InstantEstimates {
  std::optional<double> first_touch, grasp, end;
};

InstantEstimates estimateInstants(const Recording& rec) {
  InstantEstimates e;
  double max_force = 0;
  for (const auto& f : rec.frames) max_force = std::max(max_force, totalTactileForce(f));
  for (const auto& f : rec.frames) {
    const double force = totalTactileForce(f);
    if (!e.first_touch && force > kTouchForce) e.first_touch = f.time;
    if (e.first_touch && !e.grasp && force >= kGraspForceFraction * max_force) e.grasp = f.time;
  }
  e.end = rec.frames.back().time;
  return e;
}

}  // namespace

std::vector<ReportInstant> reportInstants(const TrialData& data) {
  const Recording* rec = data.recording ? &*data.recording : nullptr;
  const InstantEstimates estimates = rec ? estimateInstants(*rec) : InstantEstimates{};
  const TrialInstants recorded = data.result ? data.result->instants : TrialInstants{};
  struct Want {
    const char* key;
    const char* label;
    const char* estimated_label;
    double recorded;  // [s], negative = not reached (or no result.json)
    std::optional<double> estimate;
  };
  const Want wants[] = {{"first_touch", "first touch", "first touch", recorded.first_touch, estimates.first_touch},
                        {"grasp", "grasp", "grasp (force 90%)", recorded.grasp, estimates.grasp},
                        {"after_lift", "after lift", "end of recording", recorded.after_lift, estimates.end}};
  std::vector<ReportInstant> out;
  for (const Want& w : wants) {
    ReportInstant i;
    i.key = w.key;
    // Trials write -1 for an instant never reached (e.g. no lift); the recording may still tell.
    if (w.recorded >= 0) {
      i.time = w.recorded;
      i.label = w.label;
    } else if (w.estimate) {
      i.time = *w.estimate;
      i.label = w.estimated_label;
      i.estimated = true;
    } else {
      continue;
    }
    i.frame = rec ? frameAtOrAfter(*rec, i.time) : -1;
    out.push_back(i);
  }
  return out;
}

std::optional<double> jsonNumber(const json& object, const char* key) {
  if (!object.is_object()) return std::nullopt;
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) return std::nullopt;
  const double v = it->get<double>();
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::string> jsonString(const json& object, const char* key) {
  if (!object.is_object()) return std::nullopt;
  const auto it = object.find(key);
  if (it == object.end()) return std::nullopt;
  if (it->is_string()) return it->get<std::string>();
  if (it->is_number_integer()) return std::to_string(it->get<long long>());
  return std::nullopt;
}

std::optional<std::pair<double, double>> jsonPoint(const json& value) {
  if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) return std::nullopt;
  return std::make_pair(value[0].get<double>(), value[1].get<double>());
}

}  // namespace graspsim::report
