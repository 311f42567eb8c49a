// The teleoperated simulation against physical truths: a move moves the palm by what was asked,
// an unreachable pose is refused with the reason, closing makes hand-object contacts, a lift with
// the grasp raises the object, the recording reads back with the recording reader, and the same
// commands at the same steps give the same simulation.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/io/scene_xml.h"
#include "core/sim/recording.h"
#include "grasp/live/teleop_session.h"
#include "grasp/support/body_points.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

class TeleopSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() / ("graspsim_teleop_" + std::to_string(::getpid()));
    fs::remove_all(out_);
    fs::create_directories(out_);
    session_ = makeSession();
  }
  // The block in its most probable support mode, on ODE, recordings into out_.
  std::unique_ptr<TeleopSession> makeSession() const {
    TrialConfig cfg;
    cfg.object.name = "block";
    cfg.engine = "ode";
    TeleopOptions o;
    o.physics.engine = "ode";
    o.out_dir = out_.string();
    return std::make_unique<TeleopSession>(teleopSceneForObject(cfg, GRASPSIM_ASSET_DIR, out_.string()), o);
  }
  void TearDown() override { fs::remove_all(out_); }

  void run(double seconds) {
    const long steps = std::lround(seconds / session_->dt());
    for (long i = 0; i < steps; ++i) ASSERT_TRUE(session_->step());
  }
  // Steps until the arm's path is done (at most `limit` [s]), then `settle` [s] more.
  void runMove(double limit = 5, double settle = 0.1) {
    for (double t = 0; t < limit && session_->status()["moving"].get<bool>(); t += 0.01) run(0.01);
    run(settle);
  }
  TeleopReply command(const std::string& json_text) { return session_->apply(parseTeleopCommand(nlohmann::json::parse(json_text))); }

  fs::path out_;
  std::unique_ptr<TeleopSession> session_;
};

TEST_F(TeleopSessionTest, MoveMovesThePalmByTheAskedAmount) {
  run(0.05);
  const Vec3 p0 = session_->palmPose().translation();
  const TeleopReply r = command(R"({"cmd": "move", "dx": 0.03, "dz": -0.02})");
  ASSERT_TRUE(r.ok) << r.error;
  runMove();
  const Vec3 d = session_->palmPose().translation() - p0;
  EXPECT_NEAR(d.x(), 0.03, 0.002);
  EXPECT_NEAR(d.y(), 0.0, 0.002);
  EXPECT_NEAR(d.z(), -0.02, 0.002);
}

TEST_F(TeleopSessionTest, YawTurnsThePalmAboutTheVertical) {
  const double yaw0 = session_->status()["yaw"];
  ASSERT_TRUE(command(R"({"cmd": "move", "dyaw": 0.3})").ok);
  runMove();
  EXPECT_NEAR(session_->status()["yaw"].get<double>() - yaw0, 0.3, 0.01);
}

TEST_F(TeleopSessionTest, UnreachablePoseIsRefusedWithTheReason) {
  const Vec3 p0 = session_->palmPose().translation();
  TeleopReply r;
  int accepted = 0;
  for (; accepted < 12 && (r = command(R"({"cmd": "move", "dx": 0.2})")).ok; ++accepted) {
  }
  ASSERT_FALSE(r.ok) << "12 moves of 0.2 m were all reachable";
  EXPECT_NE(r.error.find("unreachable"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("palm at"), std::string::npos) << r.error;
  runMove(30);
  // The arm went as far as the accepted moves asked, not further.
  EXPECT_NEAR(session_->palmPose().translation().x() - p0.x(), 0.2 * accepted, 0.005);
}

TEST_F(TeleopSessionTest, MoveIntoTheTableIsRefused) {
  const TeleopReply r = command(R"({"cmd": "move", "dz": -0.2})");
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("would hit"), std::string::npos) << r.error;
}

TEST_F(TeleopSessionTest, BadCommandsAreInputErrors) {
  EXPECT_THROW(command(R"({"cmd": "fly"})"), InputError);
  EXPECT_THROW(command(R"({"cmd": "move", "dx": 5})"), InputError);
  EXPECT_THROW(command(R"({"cmd": "move", "speed": 1})"), InputError);
  EXPECT_FALSE(command(R"({"cmd": "preshape", "phi": 3})").ok);
}

TEST_F(TeleopSessionTest, CloseGraspsLiftRaisesAndTheRecordingReadsBack) {
  const TeleopScene& scene = session_->scene();
  const double object_z0 = session_->status()["object_z"];
  // Down so that the open fingers' touch points are at the object's mid-height.
  double top = -1, bottom = 1;
  for (const Vec3& p : bodyHullPoints(*scene.model, scene.object)) {
    const double z = (scene.start.X_WF[scene.model->bodies[scene.object].frame] * p).z();
    top = std::max(top, z);
    bottom = std::min(bottom, z);
  }
  const double dz = scene.hand.palmHeightForTouch((top + bottom) / 2) - session_->palmPose().translation().z();
  ASSERT_TRUE(command(R"({"cmd": "record", "on": true})").ok);
  ASSERT_TRUE(command(R"({"cmd": "move", "dz": )" + std::to_string(dz) + "}").ok);
  runMove();
  ASSERT_TRUE(command(R"({"cmd": "close"})").ok);
  for (double t = 0; t < 4 && session_->status()["controller"]["phase"] != "done"; t += 0.05) run(0.05);
  EXPECT_GE(session_->handObjectContacts(), 3) << session_->status().dump();
  const double object_z_closed = session_->status()["object_z"];  // the squeeze may have shifted it
  const TeleopReply lift = command(R"({"cmd": "lift", "height": 0.05})");
  ASSERT_TRUE(lift.ok) << lift.error;
  runMove(5, 0.3);
  const double object_z1 = session_->status()["object_z"];
  EXPECT_GT(object_z1 - object_z_closed, 0.04) << "the object rises with the hand";
  const TeleopReply stop = command(R"({"cmd": "record", "on": false})");
  ASSERT_TRUE(stop.ok);
  const fs::path dir = stop.detail["dir"].get<std::string>();
  const Recording rec = readRecording((dir / "recording.gsrec").string());
  EXPECT_EQ(rec.frames.size(), stop.detail["frames"].get<size_t>());
  ASSERT_GT(rec.frames.size(), 100u);
  const int object = scene.object;
  EXPECT_NEAR(rec.frames.back().X_WB[object].translation().z() - rec.frames.front().X_WB[object].translation().z(),
              object_z1 - object_z0, 0.005);
  EXPECT_NO_THROW(loadScene((dir / "scene.xml").string(), sceneLoadOptionsAllowing(GRASPSIM_ASSET_DIR, {})));
}

TEST_F(TeleopSessionTest, SameCommandsAtTheSameStepsGiveTheSameSimulation) {
  const std::unique_ptr<TeleopSession> twin = makeSession();
  const auto drive = [](TeleopSession& s) {
    for (int i = 0; i < 400; ++i) {
      if (i == 50) s.apply(parseTeleopCommand(nlohmann::json{{"cmd", "move"}, {"dz", -0.03}}));
      if (i == 200) s.apply(parseTeleopCommand(nlohmann::json{{"cmd", "close"}}));
      s.step();
    }
  };
  drive(*session_);
  drive(*twin);
  EXPECT_EQ(session_->status().dump(), twin->status().dump());
}

}  // namespace
}  // namespace graspsim

namespace graspsim {
namespace {

// A live run samples the scene's sensors at their rate into its recording: a range sensor on the
// palm, posed with the palm, looking down past the open fingers.
TEST(TeleopSensors, APalmRangeSensorIsSampledAtItsRateIntoTheRecording) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_teleop_sensors_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = (dir / "scene.xml").string();
  std::ofstream(file) << "<graspsim name='live_sensors'><include file='" << GRASPSIM_ASSET_DIR
                      << "/scenes/object_block.xml'/><sensor name='palm_range' kind='range1d' parent='sdh_palm' "
                         "pos='0 0 0.08' rate='50'/></graspsim>";
  TeleopOptions o;
  o.physics.engine = "ode";
  o.out_dir = (dir / "live").string();
  TeleopSession session(teleopSceneFromFile(loadScene(file, sceneLoadOptionsAllowing(GRASPSIM_ASSET_DIR, {})), file, PlannerConfig{}), o);
  ASSERT_TRUE(session.apply(parseTeleopCommand(nlohmann::json::parse(R"({"cmd": "record", "on": true})"))).ok);
  for (long i = 0; i < std::lround(0.4 / session.dt()); ++i) ASSERT_TRUE(session.step());
  const TeleopReply stop = session.apply(parseTeleopCommand(nlohmann::json::parse(R"({"cmd": "record", "on": false})")));
  ASSERT_TRUE(stop.ok);
  const Recording rec = readRecording((fs::path(stop.detail["dir"].get<std::string>()) / "recording.gsrec").string());
  ASSERT_EQ(rec.sensors.size(), 1u);
  int samples = 0;
  for (const RecordedFrame& f : rec.frames)
    for (const SensorSample& x : f.sensors) {
      ++samples;
      // At the planner's home pose the palm is beyond the table's edge: nothing below within 2 m.
      EXPECT_TRUE(std::isnan(x.range)) << x.range << " m at " << x.time;
      const Pose want = session.palmPose() * makePose(Vec3(0, 0, 0.08), Mat3(Mat3::Identity()));  // the arm holds still
      EXPECT_LT((x.X_WS.translation() - want.translation()).norm(), 1e-6) << x.time;
      EXPECT_LT((x.X_WS.linear() - want.linear()).norm(), 1e-6) << x.time;
    }
  EXPECT_NEAR(samples, 0.4 * 50, 1.5);  // 50 Hz over 0.4 s of recording
  fs::remove_all(dir);
}

TEST(TeleopSceneFromFile, FindsTheArmTheHandAndTheOneFreeBody) {
  const std::string file = std::string(GRASPSIM_ASSET_DIR) + "/scenes/object_block.xml";
  const TeleopScene s = teleopSceneFromFile(loadScene(file, sceneLoadOptionsAllowing(GRASPSIM_ASSET_DIR, {})), file, PlannerConfig{});
  ASSERT_GE(s.object, 0);
  EXPECT_EQ(s.model->bodies[s.object].name, "block");
  EXPECT_EQ(s.model->devices[s.arm].name, "lwa3");
}

}  // namespace
}  // namespace graspsim
