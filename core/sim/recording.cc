#include "core/sim/recording.h"
#include "core/sim/recording_items.h"
#include "core/sim/recording_arrays.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/common/storage_error.h"
#include "core/sensors/tactile_array.h"
#include "core/sim/simulator.h"

namespace graspsim {

using json = nlohmann::json;

int recordedInt(const json& item, const char* field, int lo, int hi, const std::string& what, const std::string& path) {
  const json& v = item.at(field);
  if (!v.is_number_integer()) throw InputError(SourceLoc{path, 0}, "recording " + what + " is not an integer");
  // Unsigned values beyond int64's range stay unsigned: compare them as such.
  const bool above = v.is_number_unsigned() ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi) : v.get<std::int64_t>() > hi;
  if (above || (!v.is_number_unsigned() && v.get<std::int64_t>() < lo))
    throw InputError(SourceLoc{path, 0}, "recording " + what + " is " + v.dump() + ", not in " + std::to_string(lo) + ".." + std::to_string(hi));
  return v.get<int>();
}

namespace {
constexpr int kRecordingVersion = 2;  // 2: the sampled sensors ("sensors"); 1 reads as none
constexpr int kContactFields = 15;  // a b geom_a geom_b p(3) n(3) depth normal_force friction(3)

// A contact's body or geometry index as stored (a double): a whole number in int's range, or the
// recording is corrupt (a plain cast of NaN or 1e300 to int is undefined behaviour).
int storedIndex(double value, const std::string& file) {
  if (!(value >= -1 && value <= 1e9) || value != std::floor(value))
    throw InputError(SourceLoc{file, 0}, "recording contact has a bad body or geometry index");
  return static_cast<int>(value);
}

// Cells of a tactile pad as the header declares it (rows x cols, each 1..1024).
int padCells(const json& pad, const std::string& file) {
  return recordedInt(pad, "rows", 1, 1024, "tactile pad's 'rows'", file) * recordedInt(pad, "cols", 1, 1024, "tactile pad's 'cols'", file);
}

}  // namespace

// Builds a Recording item by item: the header first, then the frames. readRecording feeds it the
// items of a file; a RecordingWriter keeping a copy feeds it the items it writes, so the copy is
// what reading the file back gives, bit for bit.
class RecordingAssembler {
 public:
  explicit RecordingAssembler(std::string path) : path_(std::move(path)) {}
  void add(json item) {
    if (!rec_.header) return addHeader(std::move(item));
    rec_.frames.push_back(frameFromRecordingItem(item, pad_cells_, path_));
    if (item.contains("control")) {
      if (!rec_.control) throw InputError(SourceLoc{path_, 0}, "recording frame has a control block but the header declares none");
      rec_.frames.back().control = controlSamplesFromItem(item.at("control"), static_cast<int>(rec_.header->at("joints").size()),
                                                          static_cast<int>(pad_cells_.size()), *rec_.control, path_);
    }
    if (item.contains("sensors")) rec_.frames.back().sensors = sensorSamplesFromItem(item.at("sensors"), rec_.sensors, path_);
  }
  void markTruncated() { rec_.truncated = true; }
  Recording take() {
    if (!rec_.header) throw InputError(SourceLoc{path_, 0}, "recording has no header");
    return std::move(rec_);
  }

 private:
  void addHeader(json j) {
    const std::string& path = path_;
    if (j.value("format", "") != "graspsim-recording") throw InputError(SourceLoc{path, 0}, "not a graspsim recording");
    if (!j.contains("version")) throw InputError(SourceLoc{path, 0}, "recording header has no 'version'");
    recordedInt(j, "version", 1, kRecordingVersion, "header field 'version'", path);  // refuses any other
    if (j.contains("sensors")) rec_.sensors = sensorHeaderFromItem(j.at("sensors"), path);
    for (const auto& pad : j.at("tactile")) pad_cells_.push_back(padCells(pad, path));
    if (j.contains("control")) rec_.control = controlHeaderFromItem(j.at("control"), path);
    rec_.header = std::make_shared<json>(std::move(j));
  }

  std::string path_;
  Recording rec_;
  std::vector<int> pad_cells_;  // cells of each tactile pad, header order
};

json recordingHeader(const SceneModel& model, const TactileSystem* tactile, double dt, const std::string& engine,
                     const json& extra, const std::optional<ControlStreamHeader>& control) {
  json h;
  h["format"] = "graspsim-recording";
  h["version"] = kRecordingVersion;
  h["scene"] = model.name;
  h["source"] = model.source;
  h["engine"] = engine;
  h["dt"] = dt;
  h["bodies"] = json::array();
  for (const auto& b : model.bodies) h["bodies"].push_back({{"name", b.name}, {"kind", bodyKindName(b.kind)}});
  h["joints"] = json::array();
  for (const auto& j : model.joints) h["joints"].push_back(j.name);
  h["tactile"] = json::array();
  if (tactile) {
    for (const auto& a : tactile->arrays()) {
      const Sensor& s = model.sensors[a.sensor()];
      const auto& p = std::get<TactileParams>(s.params);
      h["tactile"].push_back({{"name", s.name}, {"body", model.bodies[a.body()].name}, {"rows", p.rows},
                              {"cols", p.cols}, {"pitch", {p.pitch_x, p.pitch_y}}});
    }
  }
  h["meta"] = extra.is_object() ? extra : json::object();
  if (control) h["control"] = controlHeaderItem(*control);
  h["sensors"] = sensorHeaderItem(model);
  return h;
}
RecordingWriter::RecordingWriter(const std::string& path, const SceneModel& model, const TactileSystem* tactile,
                                 double dt, const std::string& engine, const json& extra,
                                 const std::optional<ControlStreamHeader>& control)
    : path_(path) {
  header_ = std::make_unique<json>(recordingHeader(model, tactile, dt, engine, extra, control));
  if (path.empty()) return;
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw StorageError("cannot create recording '" + path + "': " + std::strerror(errno));
  writeItem(json::to_cbor(*header_));
}

RecordingWriter::~RecordingWriter() {
  if (file_) std::fclose(file_);
}

void RecordingWriter::keepCopy() {
  if (frames_ > 0) throw std::logic_error("RecordingWriter::keepCopy after the first frame");
  if (copy_) return;
  copy_ = std::make_unique<RecordingAssembler>(path_.empty() ? "(recording in memory)" : path_);
  keepInCopy(*header_);
}

std::optional<Recording> RecordingWriter::takeCopy() {
  if (!copy_) return std::nullopt;
  Recording rec = copy_->take();
  copy_.reset();
  return rec;
}

void RecordingWriter::writeItem(const std::vector<std::uint8_t>& bytes) {
  const std::uint32_t n = static_cast<std::uint32_t>(bytes.size());
  const std::uint8_t len[4] = {std::uint8_t(n), std::uint8_t(n >> 8), std::uint8_t(n >> 16), std::uint8_t(n >> 24)};
  if (std::fwrite(len, 1, 4, file_) != 4 || std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size() ||
      std::fflush(file_) != 0)
    throw StorageError("cannot write recording '" + path_ + "': " + std::strerror(errno));
}

void RecordingWriter::write(const Simulator& sim, const TactileSystem* tactile) { write(captureFrame(sim, tactile)); }

RecordedFrame captureFrame(const Simulator& sim, const TactileSystem* tactile, SensorSampler* sensors) {
  RecordedFrame f;
  if (sensors) {
    sensors->update(sim.state(), sim.contacts(), sim.time());
    f.sensors = sensors->take();
  }
  f.time = sim.time();
  for (const auto& b : sim.bodyStates()) f.X_WB.push_back(b.X_WB);
  f.q = sim.state().q;
  f.qd = sim.state().qd;
  f.tau = sim.state().tau;
  f.contacts = sim.contacts();
  if (tactile) {
    for (const auto& a : tactile->arrays()) {
      f.tactile.push_back(a.frame().pressure);
      f.tactile_force.push_back(a.frame().total_force);
    }
  }
  return f;
}

json recordingFrameItem(const RecordedFrame& f) {
  std::vector<double> poses;
  poses.reserve(f.X_WB.size() * 7);
  for (const Pose& X : f.X_WB) {
    const Quat q(X.linear());
    const Vec3 p = X.translation();
    poses.insert(poses.end(), {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()});
  }
  std::vector<double> contacts;
  contacts.reserve(f.contacts.size() * kContactFields);
  for (const Contact& c : f.contacts)
    contacts.insert(contacts.end(), {double(c.body_a), double(c.body_b), double(c.geom_a), double(c.geom_b), c.p_W.x(),
                                     c.p_W.y(), c.p_W.z(), c.n_W.x(), c.n_W.y(), c.n_W.z(), c.depth, c.normal_force,
                                     c.friction_W.x(), c.friction_W.y(), c.friction_W.z()});
  std::vector<float> tactile;
  for (const auto& pad : f.tactile) tactile.insert(tactile.end(), pad.begin(), pad.end());
  json j;
  j["t"] = f.time;
  j["poses"] = packRecordingArray(poses.data(), poses.size());
  j["q"] = packRecordingArray(f.q.data(), f.q.size());
  j["qd"] = packRecordingArray(f.qd.data(), f.qd.size());
  j["tau"] = packRecordingArray(f.tau.data(), f.tau.size());
  j["contacts"] = packRecordingArray(contacts.data(), contacts.size());
  j["tactile"] = packRecordingArray(tactile.data(), tactile.size());
  j["tactile_force"] = f.tactile_force;
  if (!f.control.empty()) j["control"] = controlSamplesItem(f.control);
  if (!f.sensors.empty()) j["sensors"] = sensorSamplesItem(f.sensors);
  return j;
}

void RecordingWriter::write(const RecordedFrame& f) {
  if (file_ || copy_) {  // else nobody keeps the frame: it need not be encoded
    json item = recordingFrameItem(f);
    if (file_) writeItem(json::to_cbor(item));
    keepInCopy(std::move(item));
  }
  ++frames_;
}

void RecordingWriter::keepInCopy(json item) {
  if (!copy_) return;
  // The copy is decoded by the reader's checks. A frame they refuse is dropped with the whole copy
  // (the report then reads the file and notes what is wrong, as before): the copy never changes
  // what the trial writes or its result.
  try {
    copy_->add(std::move(item));
  } catch (const InputError&) {
    copy_.reset();
  }
}

RecordedFrame frameFromRecordingItem(const json& j, const std::vector<int>& pad_cells, const std::string& path) {
  RecordedFrame f;
  f.time = j.at("t").get<double>();
  const auto poses = unpackRecordingArray<double>(j.at("poses"), path, "poses");
  for (size_t k = 0; k + 7 <= poses.size(); k += 7) {
    const Quat q(poses[k + 3], poses[k + 4], poses[k + 5], poses[k + 6]);
    f.X_WB.push_back(makePose(Vec3(poses[k], poses[k + 1], poses[k + 2]), q.toRotationMatrix()));
  }
  auto vec = [&](const char* field) {
    const auto v = unpackRecordingArray<double>(j.at(field), path, field);
    return VecX(Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(v.size())));
  };
  f.q = vec("q");
  f.qd = vec("qd");
  f.tau = vec("tau");
  const auto c = unpackRecordingArray<double>(j.at("contacts"), path, "contacts");
  for (size_t k = 0; k + kContactFields <= c.size(); k += kContactFields) {
    Contact ct;
    ct.body_a = storedIndex(c[k], path), ct.body_b = storedIndex(c[k + 1], path);
    ct.geom_a = storedIndex(c[k + 2], path), ct.geom_b = storedIndex(c[k + 3], path);
    ct.p_W = Vec3(c[k + 4], c[k + 5], c[k + 6]);
    ct.n_W = Vec3(c[k + 7], c[k + 8], c[k + 9]);
    ct.depth = c[k + 10];
    ct.normal_force = c[k + 11];
    ct.friction_W = Vec3(c[k + 12], c[k + 13], c[k + 14]);
    f.contacts.push_back(ct);
  }
  const auto t = unpackRecordingArray<float>(j.at("tactile"), path, "tactile");
  size_t off = 0;
  for (int cells : pad_cells) {
    if (off + cells > t.size()) break;
    f.tactile.emplace_back(t.begin() + static_cast<long>(off), t.begin() + static_cast<long>(off + cells));
    off += cells;
  }
  f.tactile_force = j.value("tactile_force", std::vector<double>{});
  return f;
}

namespace {
Recording readItems(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path, 0}, "cannot open recording");
  std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  RecordingAssembler assembler(path);
  size_t pos = 0;
  while (pos < data.size()) {
    if (data.size() - pos < 4) {
      assembler.markTruncated();
      break;
    }
    const std::uint32_t n = data[pos] | (data[pos + 1] << 8) | (data[pos + 2] << 16) | (std::uint32_t(data[pos + 3]) << 24);
    pos += 4;
    if (data.size() - pos < n) {
      assembler.markTruncated();
      break;
    }
    json j;
    try {
      j = json::from_cbor(data.begin() + static_cast<long>(pos), data.begin() + static_cast<long>(pos + n));
    } catch (const json::exception& e) {
      throw InputError(SourceLoc{path, 0}, std::string("corrupt recording item: ") + e.what());
    }
    pos += n;
    assembler.add(std::move(j));
  }
  return assembler.take();
}
}  // namespace

std::vector<const SensorSample*> newestSensorSamples(const Recording& recording, int frame) {
  std::vector<const SensorSample*> out(recording.sensors.size(), nullptr);
  size_t missing = out.size();
  for (int k = std::min(frame, static_cast<int>(recording.frames.size()) - 1); k >= 0 && missing > 0; --k) {
    const auto& samples = recording.frames[static_cast<size_t>(k)].sensors;
    for (auto it = samples.rbegin(); it != samples.rend(); ++it) {  // newest last within a frame
      if (out[static_cast<size_t>(it->sensor)]) continue;
      out[static_cast<size_t>(it->sensor)] = &*it;
      --missing;
    }
  }
  return out;
}

Recording readRecording(const std::string& path) {
  try {
    return readItems(path);
  } catch (const json::exception& e) {  // a field missing or of the wrong type
    throw InputError(SourceLoc{path, 0}, std::string("corrupt recording: ") + e.what());
  }
}

}  // namespace graspsim
