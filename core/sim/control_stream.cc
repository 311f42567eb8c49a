// The control stream of recordings (docs/recording-format.md, "Control stream"): the header's
// "control" entry and each frame's "control" block, written and read here only.
#include <string>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/sim/recording.h"
#include "core/sim/recording_arrays.h"
#include "core/sim/recording_items.h"

namespace graspsim {

using json = nlohmann::json;

void ControlSamples::clear() {
  kind.clear();
  time.clear();
  q.clear();
  qd.clear();
  tactile.clear();
  target.clear();
}

json controlHeaderItem(const ControlStreamHeader& h) {
  return {{"period", h.period}, {"joints", h.joints}, {"kp", h.kp}, {"kd", h.kd}};
}

ControlStreamHeader controlHeaderFromItem(const json& j, const std::string& path) {
  ControlStreamHeader h;
  h.period = j.at("period").get<double>();
  h.joints = j.at("joints").get<std::vector<std::string>>();
  h.kp = j.at("kp").get<std::vector<double>>();
  h.kd = j.at("kd").get<std::vector<double>>();
  if (!(h.period > 0) || h.kp.size() != h.joints.size() || h.kd.size() != h.joints.size())
    throw InputError(SourceLoc{path, 0}, "recording header's control stream has a bad period or gain list");
  return h;
}

json controlSamplesItem(const ControlSamples& c) {
  json j;
  j["kind"] = c.kind;
  j["t"] = packRecordingArray(c.time.data(), c.time.size());
  j["q"] = packRecordingArray(c.q.data(), c.q.size());
  j["qd"] = packRecordingArray(c.qd.data(), c.qd.size());
  j["tactile"] = packRecordingArray(c.tactile.data(), c.tactile.size());
  j["target"] = packRecordingArray(c.target.data(), c.target.size());
  return j;
}

ControlSamples controlSamplesFromItem(const json& j, int njoint, int npad, const ControlStreamHeader& header,
                                      const std::string& path) {
  ControlSamples c;
  c.kind = j.at("kind").get<std::vector<int>>();
  c.time = unpackRecordingArray<double>(j.at("t"), path, "control.t");
  c.q = unpackRecordingArray<double>(j.at("q"), path, "control.q");
  c.qd = unpackRecordingArray<double>(j.at("qd"), path, "control.qd");
  c.tactile = unpackRecordingArray<double>(j.at("tactile"), path, "control.tactile");
  c.target = unpackRecordingArray<double>(j.at("target"), path, "control.target");
  const size_t n = c.time.size(), nj = static_cast<size_t>(njoint), np = static_cast<size_t>(npad);
  bool kinds_ok = c.kind.size() == n;
  for (int k : c.kind) kinds_ok = kinds_ok && (k == ControlSamples::kUpdate || k == ControlSamples::kStart);
  if (!kinds_ok || c.q.size() != n * nj || c.qd.size() != n * nj || c.tactile.size() != n * np * ControlSamples::kPadFields ||
      c.target.size() != n * header.joints.size() * 2)
    throw InputError(SourceLoc{path, 0}, "recording frame's control block does not match the header's joints, pads "
                                         "and commanded joints");
  return c;
}

}  // namespace graspsim
