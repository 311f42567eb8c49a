// The sensor samples of recordings: each payload kind round trips bit for bit, a version 1
// recording (no sensors) still reads, and samples that do not fit the header are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/io/scene_xml.h"
#include "core/sim/recording.h"
#include "core/sim/recording_items.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

struct SensorStreamFixture {
  SceneModelPtr model = loadSceneString(R"(<graspsim>
    <body name="table" kind="fixed"><geom type="box" size="1 1 0.1" pos="0 0 -0.05"/></body>
    <body name="probe" kind="kinematic" pos="0 0 0.5">
      <geom type="sphere" radius="0.01"/>
      <sensor name="scan" kind="scanner3d" width="2" height="2" rate="10"/>
      <sensor name="line" kind="line_scanner" rays="3" rate="30"/>
      <sensor name="range" kind="range1d" rate="100"/>
      <sensor name="touch" kind="switch" rate="100"/>
    </body>
  </graspsim>)");
  fs::path path = fs::temp_directory_path() / ("graspsim_sensor_stream_" + std::to_string(::getpid()) + ".gsrec");
  ~SensorStreamFixture() { fs::remove(path); }

  RecordedFrame frame(double t) const {
    RecordedFrame f;
    f.time = t;
    f.q = f.qd = f.tau = VecX::Zero(static_cast<Eigen::Index>(model->joints.size()));
    for (size_t b = 0; b < model->bodies.size(); ++b) f.X_WB.push_back(Pose::Identity());
    return f;
  }
  // One sample of each kind, values not round in binary, a no-hit among them.
  std::vector<SensorSample> samples() const {
    std::vector<SensorSample> out(4);
    for (int i = 0; i < 4; ++i) {
      out[i].sensor = i;
      out[i].time = 0.01 + i / 3.0;
      out[i].X_WS = makePose(Vec3(0.1 / 3, -0.2, 0.5 + 1e-17 * i), Vec3(0.3, -0.1, 1.0 / 7));
    }
    out[0].kind = SensorKind::Scanner3D;
    out[0].points = {0.1f / 3, 0.2f, -0.3f, 1.0f / 7, 0.0f, 1e-9f};  // two of the four rays hit
    out[1].kind = SensorKind::LineScanner;
    out[1].ranges = {0.4 / 3, std::numeric_limits<double>::quiet_NaN(), 1.0 / 7};
    out[2].kind = SensorKind::Range1D;
    out[2].range = 0.5 / 3;
    out[3].kind = SensorKind::Switch;
    out[3].on = true;
    return out;
  }
  void write(const std::vector<SensorSample>& samples) const {
    RecordingWriter w(path.string(), *model, nullptr, 0.0005, "ode", json::object());
    w.write(frame(0.0));
    RecordedFrame f = frame(0.01);
    f.sensors = samples;
    w.write(f);
  }
};

void expectSameBits(double a, double b) {
  if (std::isnan(a)) EXPECT_TRUE(std::isnan(b));
  else EXPECT_EQ(a, b);
}

TEST(SensorStream, EveryPayloadKindRoundTripsBitForBit) {
  SensorStreamFixture fx;
  fx.write(fx.samples());
  const Recording rec = readRecording(fx.path.string());
  ASSERT_EQ(rec.sensors.size(), 4u);
  EXPECT_EQ(rec.sensors[0].name, "scan");
  EXPECT_EQ(rec.sensors[0].max_points, 4);
  EXPECT_EQ(rec.sensors[1].rays, 3);
  EXPECT_EQ(rec.header->at("version"), 2);
  ASSERT_EQ(rec.frames.size(), 2u);
  EXPECT_TRUE(rec.frames[0].sensors.empty());
  const auto want = fx.samples();
  const auto& got = rec.frames[1].sensors;
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i].kind, want[i].kind) << i;
    EXPECT_EQ(got[i].sensor, want[i].sensor);
    EXPECT_EQ(got[i].time, want[i].time);
    EXPECT_EQ(got[i].X_WS.translation(), want[i].X_WS.translation());
    EXPECT_LT((got[i].X_WS.linear() - want[i].X_WS.linear()).norm(), 1e-15);
  }
  EXPECT_EQ(got[0].points, want[0].points);
  ASSERT_EQ(got[1].ranges.size(), 3u);
  for (int k = 0; k < 3; ++k) expectSameBits(got[1].ranges[k], want[1].ranges[k]);
  EXPECT_EQ(got[2].range, want[2].range);
  EXPECT_TRUE(got[3].on);
}

// Writes `items` as a recording file: each a 4-byte little-endian length, then its CBOR.
void writeItems(const std::filesystem::path& path, const std::vector<json>& items) {
  std::ofstream out(path, std::ios::binary);
  for (const json& item : items) {
    const auto bytes = json::to_cbor(item);
    const std::uint32_t n = static_cast<std::uint32_t>(bytes.size());
    const char len[4] = {char(n), char(n >> 8), char(n >> 16), char(n >> 24)};
    out.write(len, 4);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
}

TEST(SensorStream, AVersionOneRecordingStillReadsWithNoSensors) {
  SensorStreamFixture fx;
  json header = recordingHeader(*fx.model, nullptr, 0.0005, "ode", json::object());
  header["version"] = 1;  // as written before the sensor samples
  header.erase("sensors");
  writeItems(fx.path, {header, recordingFrameItem(fx.frame(0.0)), recordingFrameItem(fx.frame(0.01))});
  const Recording rec = readRecording(fx.path.string());
  EXPECT_TRUE(rec.sensors.empty());
  ASSERT_EQ(rec.frames.size(), 2u);
  EXPECT_TRUE(rec.frames[1].sensors.empty());
  EXPECT_EQ(rec.frames[1].time, 0.01);
}

void expectRefused(const SensorStreamFixture& fx, const std::vector<SensorSample>& samples, const std::string& why) {
  fx.write(samples);
  try {
    readRecording(fx.path.string());
    ADD_FAILURE() << "read a recording whose samples do not fit the header (" << why << ")";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fx.path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
}

TEST(SensorStream, SamplesThatDoNotFitTheHeaderAreRefused) {
  SensorStreamFixture fx;
  auto s = fx.samples();
  s[0].points.resize(5 * 3);  // five points from a 2 x 2 scanner
  expectRefused(fx, s, "more points");
  s = fx.samples();
  s[1].ranges.push_back(1.0);  // four ranges from three rays
  expectRefused(fx, s, "rays");
  s = fx.samples();
  s[2].sensor = 4;  // the header declares 0..3
  expectRefused(fx, s, "'sensor' is 4, not in 0..3");
}

TEST(SensorStream, AHeaderVersionThatIsNoSmallIntegerIsRefused) {
  // A float version such as 1e300 or NaN must not be cast to int (undefined behaviour).
  SensorStreamFixture fx;
  for (const json& version : {json(1e300), json(std::nan("")), json(-3), json(3), json("2")}) {
    SCOPED_TRACE(version.dump());
    json header = recordingHeader(*fx.model, nullptr, 0.0005, "ode", json::object());
    header["version"] = version;
    writeItems(fx.path, {header, recordingFrameItem(fx.frame(0.0))});
    try {
      readRecording(fx.path.string());
      ADD_FAILURE() << "read a recording of version " << version.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("'version'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace graspsim
