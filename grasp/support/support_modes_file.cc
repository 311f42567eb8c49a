#include "grasp/support/support_modes_file.h"

#include <filesystem>

#include "core/io/config_file.h"
#include "core/io/durable_files.h"
#include "core/io/strict_json.h"

namespace graspsim {

namespace {

using json = nlohmann::json;

constexpr const char* kFormat = "graspsim-support-modes";
constexpr int kVersion = 1;
// Probabilities are sums of many faces' shares: allow their round-off above 1.
const NumberRange kProbability{0, 1 + 1e-9};

json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 vec(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

// The rotation as its 9 matrix entries (row-major), so a pose read back is bit-identical to the
// one computed: a trial's start does not depend on whether its modes came from the file.
json poseToJson(const Pose& X) {
  json rotation = json::array();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rotation.push_back(X.linear()(i, j));
  return {{"translation", vec(X.translation())}, {"rotation", rotation}};
}

Pose poseFromJson(FieldReader r) {
  const std::vector<double> t = r.numbers("translation", Length::exactly(3));
  const std::vector<double> rot = r.numbers("rotation", Length::exactly(9));
  r.finish();
  Pose X = Pose::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) X.linear()(i, j) = rot[3 * i + j];
  const Mat3& R = X.linear();
  if ((R * R.transpose() - Mat3::Identity()).norm() > 1e-9 || R.determinant() < 0)
    (r.where() / "rotation").fail("not a rotation matrix (row-major, orthonormal, determinant +1)");
  X.translation() = vec(t);
  return X;
}

json modeToJson(const SupportMode& m) {
  return {{"rank", m.rank},         {"pose", poseToJson(m.X_WB)}, {"probability", m.probability},
          {"face_normal_B", vec(m.face_normal_B)}, {"faces", m.faces}, {"copies", m.copies},
          {"com_height", m.com_height}, {"height", m.height},
          {"settle", {{"rotation", m.settle_rotation}, {"shift", m.settle_shift}}}};
}

SupportMode modeFromJson(FieldReader r) {
  SupportMode m;
  m.rank = r.integer<int>("rank", 0, IntRange{0, 1000});
  m.X_WB = poseFromJson(r.object("pose"));
  m.probability = r.number("probability", kProbability);
  m.face_normal_B = vec(r.numbers("face_normal_B", Length::exactly(3)));
  m.faces = r.integer<int>("faces", 1, IntRange{1, 1000000});
  m.copies = r.integer<int>("copies", 1, IntRange{1, 1000000});
  m.com_height = r.number("com_height", NumberRange::atLeast(0));
  m.height = r.number("height", NumberRange::atLeast(0));
  FieldReader settle = r.object("settle");
  m.settle_rotation = settle.number("rotation", NumberRange::atLeast(0));
  m.settle_shift = settle.number("shift", NumberRange::atLeast(0));
  settle.finish();
  r.finish();
  return m;
}

}  // namespace

std::string supportModesPath(const std::string& asset_dir, const std::string& object) {
  return (std::filesystem::path(asset_dir) / "objects" / (object + ".support.json")).string();
}

std::string foreignSupportModesPath(const std::string& asset_dir, const std::string& object) {
  return (std::filesystem::path(asset_dir) / "objects" / "foreign" / (object + ".support.json")).string();
}

json supportModesToJson(const ObjectSupportModes& s) {
  json modes = json::array(), dropped = json::array();
  for (const SupportMode& m : s.modes) modes.push_back(modeToJson(m));
  for (const DroppedPose& d : s.dropped)
    dropped.push_back({{"probability", d.probability}, {"face_normal_B", vec(d.face_normal_B)}, {"reason", d.reason}});
  return {{"format", kFormat},         {"version", kVersion},   {"object", s.object},
          {"geometry_key", s.geometry_key}, {"reference_engine", s.reference_engine},
          {"generated_by", "graspsim support --write"}, {"modes", modes}, {"dropped", dropped}};
}

ObjectSupportModes supportModesFromJson(const json& j, const std::string& source) {
  FieldReader r(j, source);
  if (r.string("format") != kFormat) (FieldPath(source) / "format").fail(std::string("expected \"") + kFormat + "\"");
  r.integer<int>("version", kVersion, IntRange{kVersion, kVersion});
  ObjectSupportModes s;
  s.object = r.string("object");
  s.geometry_key = r.string("geometry_key");
  s.reference_engine = r.string("reference_engine");
  r.string("generated_by", "");
  for (FieldReader& m : r.objects("modes")) s.modes.push_back(modeFromJson(m));
  for (FieldReader& d : r.objects("dropped")) {
    s.dropped.push_back({d.number("probability", kProbability), vec(d.numbers("face_normal_B", Length::exactly(3))),
                         d.string("reason")});
    d.finish();
  }
  r.finish();
  for (size_t k = 0; k < s.modes.size(); ++k)
    if (s.modes[k].rank != static_cast<int>(k)) (FieldPath(source) / "modes")[k].fail("rank must be " + std::to_string(k));
  return s;
}

std::optional<ObjectSupportModes> readSupportModesFile(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  return supportModesFromJson(readConfigFile(path, "support-modes file"), path);
}

void writeSupportModesFile(const std::string& path, const ObjectSupportModes& modes) {
  writeFileAtomically(path, supportModesToJson(modes).dump(2) + "\n");
}

}  // namespace graspsim
