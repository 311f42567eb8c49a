// The control stream of recordings (docs/recording-format.md, "Control stream") survives a write
// and a read bit for bit, frames without it stay as they were, and a block that does not match
// the header is refused with the file named.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/io/scene_xml.h"
#include "core/sensors/tactile_array.h"
#include "core/sim/recording.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

struct StreamFixture {
  SceneModelPtr model = loadScene(std::string(GRASPSIM_ASSET_DIR) + "/scenes/robot_cell.xml");
  TactileSystem tactile{*model};
  fs::path path = fs::temp_directory_path() / ("graspsim_control_stream_" + std::to_string(::getpid()) + ".gsrec");
  ~StreamFixture() { fs::remove(path); }

  ControlStreamHeader header() const {
    ControlStreamHeader h;
    h.period = 0.001;
    h.joints = {model->joints[0].name, model->joints[1].name};
    h.kp = {20.0, 0.5};
    h.kd = {0.15, 0.002};
    return h;
  }
  // Two samples whose values are all different and not round in binary.
  ControlSamples samples() const {
    ControlSamples c;
    const size_t nj = model->joints.size(), np = tactile.arrays().size();
    c.kind = {ControlSamples::kStart, ControlSamples::kUpdate};
    c.time = {1.0 / 3, 1.0 / 3 + 0.001};
    for (size_t k = 0; k < 2 * nj; ++k) c.q.push_back(0.1 * k + 1.0 / 7), c.qd.push_back(-0.01 * k - 1.0 / 11);
    for (size_t k = 0; k < 2 * np * ControlSamples::kPadFields; ++k) c.tactile.push_back(k / 13.0);
    c.target = {0.1, 0.0, -0.2, 0.0, 0.1 + 1e-17, 0.3, -0.2, 1.0 / 9};
    return c;
  }
  RecordedFrame frame(double t) const {
    RecordedFrame f;
    f.time = t;
    f.q = f.qd = f.tau = VecX::Zero(static_cast<Eigen::Index>(model->joints.size()));
    return f;
  }
};

TEST(ControlStream, SamplesRoundTripBitForBitAndFramesWithoutThemStayEmpty) {
  StreamFixture fx;
  {
    RecordingWriter w(fx.path.string(), *fx.model, &fx.tactile, 0.0005, "ode", nlohmann::json::object(), fx.header());
    w.write(fx.frame(0.0));
    RecordedFrame with = fx.frame(0.01);
    with.control = fx.samples();
    w.write(with);
  }
  const Recording rec = readRecording(fx.path.string());
  ASSERT_TRUE(rec.control.has_value());
  EXPECT_EQ(rec.control->joints, fx.header().joints);
  EXPECT_EQ(rec.control->kp, fx.header().kp);
  EXPECT_EQ(rec.control->period, 0.001);
  ASSERT_EQ(rec.frames.size(), 2u);
  EXPECT_TRUE(rec.frames[0].control.empty());
  const ControlSamples& got = rec.frames[1].control;
  const ControlSamples want = fx.samples();
  EXPECT_EQ(got.kind, want.kind);
  EXPECT_EQ(got.time, want.time);
  EXPECT_EQ(got.q, want.q);
  EXPECT_EQ(got.qd, want.qd);
  EXPECT_EQ(got.tactile, want.tactile);
  EXPECT_EQ(got.target, want.target);
}

TEST(ControlStream, ARecordingWithoutTheStreamHasNoneAndAMismatchedBlockIsRefused) {
  StreamFixture fx;
  {
    RecordingWriter w(fx.path.string(), *fx.model, &fx.tactile, 0.0005, "ode", nlohmann::json::object());
    w.write(fx.frame(0.0));
  }
  EXPECT_FALSE(readRecording(fx.path.string()).control.has_value());
  {
    RecordingWriter w(fx.path.string(), *fx.model, &fx.tactile, 0.0005, "ode", nlohmann::json::object(), fx.header());
    RecordedFrame bad = fx.frame(0.0);
    bad.control = fx.samples();
    bad.control.target.pop_back();  // one number short of 2 samples x 2 joints x 2
    w.write(bad);
  }
  try {
    readRecording(fx.path.string());
    FAIL() << "a control block of the wrong size was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fx.path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("control block"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspsim
