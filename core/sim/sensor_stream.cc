// The sampled sensors of recordings (docs/recording-format.md, "Sensor samples"): the header's
// "sensors" entry and each frame's "sensors" block, written and read here only.
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/sim/recording.h"
#include "core/sim/recording_arrays.h"
#include "core/sim/recording_items.h"

namespace graspsim {

using json = nlohmann::json;

namespace {

constexpr int kPoseFields = 7;  // x y z [m], qw qx qy qz

json sensorEntry(const SceneModel& model, const Sensor& s) {
  json e{{"name", s.name}, {"kind", sensorKindName(s.kind)}, {"body", s.body}, {"rate", sensorRate(s)}};
  if (const auto* p = std::get_if<Scanner3DParams>(&s.params))
    e.update({{"width", p->width}, {"height", p->height}, {"fov_x", p->fov_x}, {"fov_y", p->fov_y},
              {"min_range", p->min_range}, {"max_range", p->max_range}});
  else if (const auto* p = std::get_if<LineScannerParams>(&s.params))
    e.update({{"rays", p->rays}, {"fov", p->fov}, {"min_range", p->min_range}, {"max_range", p->max_range}});
  else if (const auto* p = std::get_if<Range1DParams>(&s.params))
    e.update({{"min_range", p->min_range}, {"max_range", p->max_range}});
  else if (const auto* p = std::get_if<SwitchParams>(&s.params))
    e.update({{"target", p->target.empty() ? -1 : model.findBody(p->target)}, {"threshold", p->threshold}});
  return e;
}

[[noreturn]] void refuse(const std::string& path, const std::string& what) {
  throw InputError(SourceLoc{path, 0}, "recording " + what);
}

int boundedInt(const json& e, const char* field, int lo, int hi, const std::string& path) {
  return recordedInt(e, field, lo, hi, std::string("sensor field '") + field + "'", path);
}

SensorKind kindFromName(const std::string& name, const std::string& path) {
  for (SensorKind k : {SensorKind::Scanner3D, SensorKind::LineScanner, SensorKind::Range1D, SensorKind::Switch})
    if (name == sensorKindName(k)) return k;
  refuse(path, "header declares a sensor of unknown kind '" + name + "'");
}

Pose poseFromItem(const json& j, const std::string& path) {
  const auto v = unpackRecordingArray<double>(j, path, "sensors.pose");
  if (v.size() != kPoseFields) refuse(path, "sensor sample's pose is not 7 numbers");
  return makePose(Vec3(v[0], v[1], v[2]), Quat(v[3], v[4], v[5], v[6]).normalized().toRotationMatrix());
}

// The kind's payload of one sample, checked against its header entry.
void payloadFromItem(const json& j, const RecordedSensor& rs, SensorSample& s, const std::string& path) {
  switch (rs.kind) {
    case SensorKind::Range1D: s.range = j.at("range").get<double>(); break;
    case SensorKind::LineScanner:
      s.ranges = unpackRecordingArray<double>(j.at("ranges"), path, "sensors.ranges");
      if (s.ranges.size() != static_cast<size_t>(rs.rays)) refuse(path, "line scan sample does not have the header's rays");
      break;
    case SensorKind::Scanner3D:
      s.points = unpackRecordingArray<float>(j.at("points"), path, "sensors.points");
      if (s.points.size() % 3 || s.points.size() / 3 > static_cast<size_t>(rs.max_points))
        refuse(path, "3D scan sample holds more points than the header's width x height, or a partial one");
      break;
    case SensorKind::Switch: s.on = j.at("on").get<bool>(); break;
    default: break;
  }
}

}  // namespace

json sensorHeaderItem(const SceneModel& model) {
  json out = json::array();
  for (int s : sampledSensors(model)) out.push_back(sensorEntry(model, model.sensors[s]));
  return out;
}

std::vector<RecordedSensor> sensorHeaderFromItem(const json& item, const std::string& path) {
  if (!item.is_array()) refuse(path, "header's 'sensors' is not an array");
  std::vector<RecordedSensor> out;
  for (const json& e : item) {
    RecordedSensor rs;
    rs.name = e.at("name").get<std::string>();
    rs.kind = kindFromName(e.at("kind").get<std::string>(), path);
    // The scene format's own limits (core/scene/compile.cc): a header cannot promise larger samples.
    if (rs.kind == SensorKind::LineScanner) {
      rs.rays = boundedInt(e, "rays", 1, 100000, path);
      rs.fov = e.at("fov").get<double>();
    }
    if (rs.kind != SensorKind::Switch) rs.max_range = e.at("max_range").get<double>();
    if (rs.kind == SensorKind::Scanner3D)
      rs.max_points = boundedInt(e, "width", 1, 4096, path) * boundedInt(e, "height", 1, 4096, path);
    out.push_back(std::move(rs));
  }
  return out;
}

json sensorSamplesItem(const std::vector<SensorSample>& samples) {
  json out = json::array();
  for (const SensorSample& s : samples) {
    const Quat q(s.X_WS.linear());
    const Vec3 p = s.X_WS.translation();
    const double pose[kPoseFields] = {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
    json j{{"t", s.time}, {"sensor", s.sensor}, {"pose", packRecordingArray(pose, kPoseFields)}};
    switch (s.kind) {
      case SensorKind::Range1D: j["range"] = s.range; break;  // NaN (nothing within range) is a CBOR NaN
      case SensorKind::LineScanner: j["ranges"] = packRecordingArray(s.ranges.data(), s.ranges.size()); break;
      case SensorKind::Scanner3D: j["points"] = packRecordingArray(s.points.data(), s.points.size()); break;
      case SensorKind::Switch: j["on"] = s.on; break;
      default: break;
    }
    out.push_back(std::move(j));
  }
  return out;
}

std::vector<SensorSample> sensorSamplesFromItem(const json& item, const std::vector<RecordedSensor>& sensors,
                                                const std::string& path) {
  if (!item.is_array()) refuse(path, "frame's 'sensors' is not an array");
  std::vector<SensorSample> out;
  for (const json& j : item) {
    SensorSample s;
    s.time = j.at("t").get<double>();
    s.sensor = boundedInt(j, "sensor", 0, static_cast<int>(sensors.size()) - 1, path);  // the header's sensors
    s.X_WS = poseFromItem(j.at("pose"), path);
    s.kind = sensors[static_cast<size_t>(s.sensor)].kind;
    payloadFromItem(j, sensors[static_cast<size_t>(s.sensor)], s, path);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace graspsim
