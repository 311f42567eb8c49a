// Recordings of simulations: what the viewer and the reports read. Format (docs/recording-format.md):
// a file of length-prefixed CBOR items (4-byte little-endian length, then the item). The first
// item is the header (scene, bodies, joints, tactile pads, engine, dt); each further item is one
// frame. Frames are appended and flushed as they are written, so a run that dies keeps every frame
// before the crash; a reader ignores a truncated last item.
#pragma once

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/physics/contact.h"
#include "core/scene/model.h"
#include "core/sensors/sensor_sampler.h"

namespace graspsim {

class Simulator;
class TactileSystem;
class RecordingAssembler;

// The controller's stream (docs/recording-format.md, "Control stream"): every control update of a
// grasp controller since the previous frame, with what it read and what it commanded, so a
// controller can be replayed against the recording. Flat arrays, sample-major.
struct ControlSamples {
  static constexpr int kUpdate = 0;  // kind: one control period of the controller
  static constexpr int kStart = 1;   // kind: the controller started from this reading
  static constexpr int kPadFields = 8;  // per pad: frame time [s], total force [N], centroid_W (3) [m], normal_W (3)
  std::vector<int> kind;         // (n)
  std::vector<double> time;      // (n) [s] of the joint reading
  std::vector<double> q, qd;     // (n x njoint) joint reading [rad | m], [rad/s | m/s]
  std::vector<double> tactile;   // (n x npad x kPadFields) the pads' latest frames, header order
  std::vector<double> target;    // (n x ncommanded x 2) q target [rad], qd target [rad/s] after the sample
  size_t size() const { return time.size(); }
  bool empty() const { return time.empty(); }
  void clear();
};

// The header's description of the control stream: the commanded joints and their servo gains.
struct ControlStreamHeader {
  double period = 0;                 // [s] control period
  std::vector<std::string> joints;   // commanded joints, the order of ControlSamples::target
  std::vector<double> kp, kd;        // [N m/rad], [N m s/rad] their PD gains
};

struct RecordedFrame {
  double time = 0;                 // [s]
  std::vector<Pose> X_WB;          // (nbody) body frame poses in the world
  VecX q, qd, tau;                 // (njoint)
  ContactList contacts;            // with forces
  std::vector<std::vector<float>> tactile;  // per pad (header order): rows*cols pressures [Pa]
  std::vector<double> tactile_force;        // per pad: total normal force [N]
  ControlSamples control;                   // control updates since the previous frame (often none)
  std::vector<SensorSample> sensors;        // range and switch sensor readings since the previous frame
};

// A sampled sensor as a recording header declares it ("sensors"): what a reader needs to check
// the samples' sizes (and a viewer to draw them).
struct RecordedSensor {
  std::string name;
  SensorKind kind = SensorKind::Range1D;
  int rays = 0;        // line_scanner: ranges per sample
  double fov = 0;      // line_scanner: full fan angle [rad] (ray i at -fov/2 + fov i/(rays-1) about +y)
  int max_points = 0;  // scanner3d: width x height, the most hits a sample can hold
  double max_range = 0;  // range sensors [m]
};

// What a recording stores of the simulation's current state (also what live viewers receive).
// With `sensors`, it first reads the sensors due now, then moves every sample not yet recorded
// into the frame.
RecordedFrame captureFrame(const Simulator& sim, const TactileSystem* tactile, SensorSampler* sensors = nullptr);

// The header item a RecordingWriter writes first (docs/recording-format.md): what a viewer needs to
// draw frames of this model before (or without) a recording file, e.g. a live simulation's.
nlohmann::json recordingHeader(const SceneModel& model, const TactileSystem* tactile, double dt, const std::string& engine,
                               const nlohmann::json& extra, const std::optional<ControlStreamHeader>& control = std::nullopt);

struct Recording {
  std::shared_ptr<nlohmann::json> header;  // the header object
  std::optional<ControlStreamHeader> control;  // the header's control stream, if it declares one
  std::vector<RecordedSensor> sensors;         // the header's sampled sensors (none before version 2)
  std::vector<RecordedFrame> frames;
  bool truncated = false;  // the last item was incomplete (a run that died while writing)
};

class RecordingWriter {
 public:
  // Creates/truncates `path` and writes the header. `extra` (a JSON object) is stored in the
  // header under "meta" (engine name, seed, trial id, ...).
  // `control`, when given, declares the control stream that frames may carry.
  // An empty `path` writes no file: frames then only reach the copy (keepCopy), and without one
  // write() encodes nothing (a campaign run without recordings).
  RecordingWriter(const std::string& path, const SceneModel& model, const TactileSystem* tactile, double dt,
                  const std::string& engine, const nlohmann::json& extra, const std::optional<ControlStreamHeader>& control = std::nullopt);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  void write(const Simulator& sim, const TactileSystem* tactile);
  void write(const RecordedFrame& frame);
  size_t framesWritten() const { return frames_; }  // frames handed to write(), filed or not
  const std::string& path() const { return path_; }  // empty: no file

  // From now on (before the first frame) the writer also keeps the recording in memory as
  // readRecording would return it from the file: the items it writes, decoded by the same code
  // without the file and the CBOR round trip. For a report made right after the run.
  void keepCopy();
  // The kept copy (header and every frame written so far), moved out; nothing without keepCopy(),
  // or when an item failed the reader's checks (then only the file has it). The writer keeps no
  // copy afterwards.
  std::optional<Recording> takeCopy();

 private:
  void writeItem(const std::vector<std::uint8_t>& bytes);
  void keepInCopy(nlohmann::json item);
  std::string path_;
  std::FILE* file_ = nullptr;
  size_t frames_ = 0;
  std::unique_ptr<nlohmann::json> header_;    // the header item, for a copy that starts later
  std::unique_ptr<RecordingAssembler> copy_;  // null unless keepCopy()
};

// Throws InputError naming the file on anything but a truncated tail.
Recording readRecording(const std::string& path);

// Per header sensor, its newest sample in frames 0..frame (null where none): frames hold only the
// samples read since the previous frame.
std::vector<const SensorSample*> newestSensorSamples(const Recording& recording, int frame);

}  // namespace graspsim
