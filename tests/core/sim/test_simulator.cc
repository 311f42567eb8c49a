// The simulator loop on every engine: control, the SDH, tactile sensing, determinism, blow-ups.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/control/velocity_ramp.h"
#include "core/sim/recording.h"
#include "tests/core/sim/sim_fixtures.h"

namespace graspsim {
namespace {

using testing::ControlledRun;
using testing::handScene;

class SimulatorOn : public ::testing::TestWithParam<std::string> {};

// Settling time of a proximal joint step of 0.3 rad under the default PD gains (documented in
// docs/contact-model.md): the joint stays within 2% of the step after this time.
constexpr double kSettleTime = 0.25;

TEST_P(SimulatorOn, FingerJointStepSettlesWithinTwoPercent) {
  ControlledRun run(loadSceneString(handScene("")), GetParam());
  const int j = run.sim.model().joint("sdh_thumb_proximal_joint");
  const double q0 = run.sim.state().q[j], step = 0.3;
  run.pd.setReference(j, q0 + step);
  double last_outside = 0;
  ASSERT_TRUE(run.run(0.8, [&] {
    if (std::abs(run.sim.state().q[j] - (q0 + step)) > 0.02 * step) last_outside = run.sim.time();
  }));
  EXPECT_LT(last_outside, kSettleTime) << "settled only after " << last_outside << " s";
  EXPECT_NEAR(run.sim.state().q[j], q0 + step, 0.02 * step);
}

TEST_P(SimulatorOn, VelocityRampBringsAllSdhJointsToTheirTargetsTogether) {
  ControlledRun run(loadSceneString(handScene("")), GetParam());
  const SceneModel& m = run.sim.model();
  const Device& sdh = m.devices[m.device("sdh")];
  const int n = static_cast<int>(sdh.dofs.size());
  VecX q0(n), q1(n), vmax(n), amax(n);
  for (int k = 0; k < n; ++k) {
    const Joint& j = m.joints[sdh.dofs[k]];
    q0[k] = run.sim.state().q[sdh.dofs[k]];
    // Knuckle towards the centric grip, the fingers opening (no finger can meet another).
    q1[k] = q0[k] + (k == 0 ? 0.5 : -(0.3 + 0.05 * k));
    vmax[k] = j.limits.velocity;
    amax[k] = j.limits.acceleration;
  }
  const SynchronousRamp ramp(q0, q1, vmax, amax);
  VecX q, qd;
  // When does each joint first come within 2% of its travel from the target?
  std::vector<double> arrival(n, -1);
  ASSERT_TRUE(run.run(ramp.duration() + 0.5, [&] {
    ramp.sample(run.sim.time(), q, qd);
    for (int k = 0; k < n; ++k) {
      run.pd.setReference(sdh.dofs[k], q[k], qd[k]);
      const double err = std::abs(run.sim.state().q[sdh.dofs[k]] - q1[k]);
      if (arrival[k] < 0 && err < 0.02 * std::abs(q1[k] - q0[k])) arrival[k] = run.sim.time();
    }
  }));
  // The references arrive together by construction; the joints follow them with the PD lag, so
  // we ask for arrival within the ramp's end plus the settle time, all joints within 60 ms.
  const double first = *std::min_element(arrival.begin(), arrival.end());
  const double last = *std::max_element(arrival.begin(), arrival.end());
  EXPECT_GT(first, 0) << "some joint never arrived";
  EXPECT_LT(last - first, 0.06);
  EXPECT_LT(last, ramp.duration() + kSettleTime);
}

TEST_P(SimulatorOn, TactilePadPressedOnBoxFaceReportsTheForce) {
  // A rigid plate carrying a pad on its lower face (the plate's face is the pad's 47.6 x 20.4 mm
  // sensing area) rests on a fixed box; weight plus a known push.
  auto model = loadSceneString(R"(<graspsim>
    <body name="block" kind="fixed" material="wood"><geom type="box" size="0.1 0.1 0.04" pos="0 0 -0.02"/></body>
    <body name="plate" kind="rigid" material="rubber" pos="0 0 0.005">
      <inertial mass="0.2" inertia="1e-4 1e-4 1e-4"/>
      <geom type="box" size="0.0476 0.0204 0.01"/>
      <sensor name="pad" kind="tactile" pos="0 0 -0.005" rpy="3.14159265358979 0 0" rows="14" cols="6" pitch="0.0034"/>
    </body>
  </graspsim>)");
  PhysicsConfig config;
  config.engine = GetParam();
  Simulator sim(model, config);
  TactileSystem tactile(*model);
  const double push = 5.0, weight = 0.2 * 9.81;
  for (int i = 0; i < 2000; ++i) {
    sim.addBodyWrench(model->body("plate"), Vec3(0, 0, -push));
    ASSERT_TRUE(sim.step()) << sim.failure()->message;
    tactile.update(sim.state(), sim.contacts(), sim.dt());
  }
  const TactileFrame& f = tactile.arrays()[0].frame();
  EXPECT_NEAR(f.total_force, push + weight, 0.05 * (push + weight));
  EXPECT_GT(f.active_cells, 4);
}

TEST_P(SimulatorOn, SdhClosesOnFixedCylinderAndStopsAtItsSurface) {
  auto model = loadSceneString(handScene(
      "<body name='post' kind='fixed' material='plastic'><geom type='cylinder' radius='0.03' length='0.14' pos='0 0 0.07'/></body>"));
  ControlledRun run(model, GetParam());
  const SceneModel& m = *model;
  // Centric grip; drive every proximal joint towards a closed angle the cylinder prevents. The post
  // (14 cm) reaches between the distal links but stays below the finger bases.
  run.pd.setReference(m.joint("sdh_knuckle"), kPi / 3);
  ASSERT_TRUE(run.run(0.3));
  const char* fingers[] = {"f1", "f2", "thumb"};
  for (const char* f : fingers) run.pd.setReference(m.joint(std::string("sdh_") + f + "_proximal_joint"), 1.2);
  ASSERT_TRUE(run.run(2.2)) << run.sim.failure()->message;
  const VecX q_before = run.sim.state().q;
  ASSERT_TRUE(run.run(0.3)) << run.sim.failure()->message;
  const int post = m.body("post");
  for (const char* f : fingers) {
    const int j = m.joint(std::string("sdh_") + f + "_proximal_joint");
    EXPECT_LT(run.sim.state().q[j], 1.0) << f << ": the cylinder must stop the finger";
    // Stopped: over the last 0.3 s the joint moved less than 0.03 rad (pyramid friction in ODE
    // lets a finger creep a little along the surface; it must not keep closing).
    EXPECT_LT(std::abs(run.sim.state().q[j] - q_before[j]), 0.03) << f << " still moving";
    // Held at the effort limit: the PD saturates.
    EXPECT_NEAR(std::abs(run.sim.state().tau[j]), m.joints[j].limits.effort, 1e-9) << f;
  }
  int touching = 0;
  for (const Contact& c : run.sim.contacts()) {
    if (c.body_a != post && c.body_b != post) continue;
    ++touching;
    const double mu = m.contact(m.bodies[c.body_a].geometries[c.geom_a].material,
                                m.bodies[c.body_b].geometries[c.geom_b].material).friction;
    EXPECT_LE(c.friction_W.norm(), mu * c.normal_force * 1.01 + 1e-6) << "outside the friction cone";
    EXPECT_LT(c.depth, 0.005);
  }
  EXPECT_GE(touching, 3);
}

TEST_P(SimulatorOn, SameGraspRunTwiceGivesBitIdenticalRecordings) {
  namespace fs = std::filesystem;
  auto once = [&](const std::string& path) {
    auto model = loadSceneString(handScene(
        "<body name='can' kind='rigid' material='aluminum' density='800' pos='0.005 0 0.06'>"
        "<geom type='cylinder' radius='0.033' length='0.12'/></body>"));
    ControlledRun run(model, GetParam());
    RecordingWriter rec(path, *model, &run.tactile, run.sim.dt(), GetParam(), nlohmann::json::object());
    const SceneModel& m = *model;
    run.pd.setReference(m.joint("sdh_knuckle"), kPi / 3);
    long k = 0;
    run.run(3.0, [&] {
      if (run.sim.time() > 0.3)
        for (const char* f : {"f1", "f2", "thumb"}) run.pd.setReference(m.joint(std::string("sdh_") + f + "_proximal_joint"), 1.0);
      if (k++ % 10 == 0) rec.write(run.sim, &run.tactile);
    });
    return rec.framesWritten();
  };
  const fs::path dir = fs::temp_directory_path() / ("graspsim_det_" + GetParam() + std::to_string(::getpid()));
  fs::create_directories(dir);
  ASSERT_GT(once((dir / "a.gsrec").string()), 100u);
  once((dir / "b.gsrec").string());
  std::ifstream a(dir / "a.gsrec", std::ios::binary), b(dir / "b.gsrec", std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(a)), {}), sb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_EQ(sa.size(), sb.size());
  EXPECT_TRUE(sa == sb) << "recordings differ";
  const Recording rec = readRecording((dir / "a.gsrec").string());
  EXPECT_FALSE(rec.truncated);
  EXPECT_GT(rec.frames.size(), 100u);
  fs::remove_all(dir);
}

// Bitwise equality of doubles (NaN included), for "the same bits" checks.
template <class T>
bool sameBits(const T* a, const T* b, size_t n) {
  return n == 0 || std::memcmp(a, b, n * sizeof(T)) == 0;
}
bool sameBits(const VecX& a, const VecX& b) { return a.size() == b.size() && sameBits(a.data(), b.data(), size_t(a.size())); }

// Every frame field of a recording read back from the file, against the copy kept while writing.
void expectSameFrames(const Recording& file, const Recording& kept) {
  ASSERT_EQ(file.frames.size(), kept.frames.size());
  for (size_t k = 0; k < file.frames.size(); ++k) {
    const RecordedFrame &a = file.frames[k], &b = kept.frames[k];
    ASSERT_TRUE(sameBits(&a.time, &b.time, 1)) << "frame " << k;
    ASSERT_EQ(a.X_WB.size(), b.X_WB.size());
    for (size_t i = 0; i < a.X_WB.size(); ++i)
      ASSERT_TRUE(sameBits(a.X_WB[i].matrix().data(), b.X_WB[i].matrix().data(), 16)) << "frame " << k << " body " << i;
    ASSERT_TRUE(sameBits(a.q, b.q) && sameBits(a.qd, b.qd) && sameBits(a.tau, b.tau)) << "frame " << k;
    ASSERT_EQ(a.contacts.size(), b.contacts.size()) << "frame " << k;
    for (size_t i = 0; i < a.contacts.size(); ++i) {
      const Contact &ca = a.contacts[i], &cb = b.contacts[i];
      ASSERT_TRUE(ca.body_a == cb.body_a && ca.body_b == cb.body_b && ca.geom_a == cb.geom_a && ca.geom_b == cb.geom_b);
      const double va[] = {ca.p_W.x(), ca.p_W.y(), ca.p_W.z(), ca.n_W.x(), ca.n_W.y(), ca.n_W.z(), ca.depth,
                           ca.normal_force, ca.friction_W.x(), ca.friction_W.y(), ca.friction_W.z()};
      const double vb[] = {cb.p_W.x(), cb.p_W.y(), cb.p_W.z(), cb.n_W.x(), cb.n_W.y(), cb.n_W.z(), cb.depth,
                           cb.normal_force, cb.friction_W.x(), cb.friction_W.y(), cb.friction_W.z()};
      ASSERT_TRUE(sameBits(va, vb, 11)) << "frame " << k << " contact " << i;
    }
    ASSERT_EQ(a.tactile.size(), b.tactile.size());
    for (size_t i = 0; i < a.tactile.size(); ++i)
      ASSERT_TRUE(a.tactile[i].size() == b.tactile[i].size() && sameBits(a.tactile[i].data(), b.tactile[i].data(), a.tactile[i].size()));
    ASSERT_TRUE(a.tactile_force.size() == b.tactile_force.size() &&
                sameBits(a.tactile_force.data(), b.tactile_force.data(), a.tactile_force.size()));
    ASSERT_EQ(a.control.size(), b.control.size());
    ASSERT_EQ(a.sensors.size(), b.sensors.size());
  }
}

// What a report made right after a trial reads instead of the file (RecordingWriter::keepCopy)
// must be the file's content, bit for bit: poses go through quaternions on the way, so a copy of
// the frames as captured would differ in the last bits of the rotations. A writer without a file
// (a campaign with `recordings: false`) keeps the same copy; without a copy it keeps nothing.
TEST_P(SimulatorOn, KeptCopyOfARecordingIsTheFileReadBackBitForBit) {
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / ("graspsim_kept_" + GetParam() + std::to_string(::getpid()) + ".gsrec");
  auto model = loadSceneString(handScene(
      "<body name='can' kind='rigid' material='aluminum' density='800' pos='0.005 0 0.06'>"
      "<geom type='cylinder' radius='0.033' length='0.12'/></body>"));
  ControlledRun run(model, GetParam());
  std::optional<Recording> kept, kept_without_file;
  {
    RecordingWriter rec(path.string(), *model, &run.tactile, run.sim.dt(), GetParam(), {{"trial", "kept"}});
    RecordingWriter in_memory("", *model, &run.tactile, run.sim.dt(), GetParam(), {{"trial", "kept"}});
    RecordingWriter discarding("", *model, &run.tactile, run.sim.dt(), GetParam(), {{"trial", "kept"}});
    rec.keepCopy();
    in_memory.keepCopy();
    const SceneModel& m = *model;
    long k = 0;
    run.run(1.5, [&] {
      if (run.sim.time() > 0.3)
        for (const char* f : {"f1", "f2", "thumb"}) run.pd.setReference(m.joint(std::string("sdh_") + f + "_proximal_joint"), 1.0);
      if (k++ % 10 == 0)
        for (RecordingWriter* w : {&rec, &in_memory, &discarding}) w->write(run.sim, &run.tactile);
    });
    kept = rec.takeCopy();
    EXPECT_FALSE(rec.takeCopy()) << "the copy is moved out once";
    kept_without_file = in_memory.takeCopy();
    EXPECT_EQ(discarding.framesWritten(), rec.framesWritten());
    EXPECT_FALSE(discarding.takeCopy()) << "no file and no copy keeps nothing";
  }
  const Recording file = readRecording(path.string());
  fs::remove(path);
  ASSERT_TRUE(kept);
  EXPECT_GT(file.frames.size(), 100u);
  size_t contacts = 0;
  for (const auto& f : file.frames) contacts += f.contacts.size();
  EXPECT_GT(contacts, 0u) << "the fingers never touched the can: the test would not cover contacts";
  EXPECT_EQ(*file.header, *kept->header);
  EXPECT_EQ(file.truncated, kept->truncated);
  EXPECT_EQ(file.sensors.size(), kept->sensors.size());
  expectSameFrames(file, *kept);
  ASSERT_TRUE(kept_without_file);
  EXPECT_EQ(*file.header, *kept_without_file->header);
  expectSameFrames(file, *kept_without_file);
}

// The SDH under a kinematic slider (its palm lowered by a prismatic joint) above a box resting on
// the table: steps without dynamics must move what is kinematic as the real steps do, keep the
// clock bit for bit, leave the box where it rests, and hand over a state the engine continues
// from without a jump.
std::string sliderHandScene() {
  return "<graspsim>\n"
         "<body name='table' kind='fixed' material='wood'><geom type='box' size='0.6 0.6 0.04' pos='0 0 -0.02'/></body>\n"
         "<body name='box' kind='rigid' density='500' pos='0.25 0 0.025'><geom type='box' size='0.05 0.05 0.05'/></body>\n"
         "<body name='slider' kind='kinematic' pos='0 0 0.40' rpy='3.14159265358979 0 0' mass='1'>"
         "<joint name='lower' type='prismatic' axis='0 0 1' lower='-0.5' upper='0.5' velocity='1' acceleration='4' effort='100'/>"
         "<geom type='box' size='0.02 0.02 0.02'/><frame name='mount'/></body>\n"
         "<include file='" + testing::assetDir() + "/robots/sdh.xml' parent='mount'/>\n</graspsim>\n";
}

TEST_P(SimulatorOn, StepsWithoutDynamicsMoveTheKinematicBodiesOnTheSameClock) {
  auto model = loadSceneString(sliderHandScene());
  const SceneModel& m = *model;
  const int lower = m.joint("lower"), box = m.body("box"), palm = m.body("sdh_palm");
  ControlledRun free_run(model, GetParam()), real_run(model, GetParam());
  const Pose box_at_rest = free_run.sim.bodyStates()[box].X_WB;
  // The palm descends at 0.1 m/s (the slider's axis points down after the flip): 0.2 s, 400 steps.
  auto drive = [&](ControlledRun& run) {
    return [&run, lower] { run.sim.commandKinematicJoint(lower, 0.1 * (run.sim.time() + run.sim.dt()), 0.1); };
  };
  SteppingLoop free_loop(free_run.sim, free_run.pd, &free_run.tactile, LoopTiming{0.001, 0});
  free_loop.skipDynamicsFor(400);
  ASSERT_EQ(free_loop.runSteps(400, [&](double) { drive(free_run)(); }), LoopEnd::Elapsed);
  ASSERT_TRUE(real_run.run(0.2, drive(real_run)));
  EXPECT_EQ(free_run.sim.time(), real_run.sim.time());  // the same running sum, bit for bit
  EXPECT_EQ(free_run.sim.stepCount(), 400);
  EXPECT_TRUE(free_run.sim.contacts().empty());
  const Pose& X_free = free_run.sim.bodyStates()[palm].X_WB;
  EXPECT_LT((X_free.translation() - real_run.sim.bodyStates()[palm].X_WB.translation()).norm(), 1e-9);
  EXPECT_NEAR(X_free.translation().z(), 0.40 - 0.02, 1e-4) << "the palm went down 2 cm (to the last control period)";
  EXPECT_TRUE(free_run.sim.bodyStates()[box].X_WB.isApprox(box_at_rest, 1e-12)) << "the box stays where it rests";
  // Finger links ride with the palm: the palm's downward speed, their joints at rest.
  const Vec3 v_tip = free_run.sim.bodyStates()[m.body("sdh_thumb_distal")].V_WB.linear;
  EXPECT_NEAR(v_tip.z(), -0.1, 1e-9);
  // The engine takes over from there: the next 0.2 s of real steps run without a jump.
  ASSERT_TRUE(free_run.run(0.2, drive(free_run)));
  ASSERT_TRUE(real_run.run(0.2, drive(real_run)));
  EXPECT_LT((free_run.sim.bodyStates()[box].X_WB.translation() - box_at_rest.translation()).norm(), 5e-4);
  const int thumb = m.joint("sdh_thumb_proximal_joint");
  EXPECT_NEAR(free_run.sim.state().q[thumb], real_run.sim.state().q[thumb], 2e-3);
  EXPECT_LT((free_run.sim.bodyStates()[palm].X_WB.translation() - real_run.sim.bodyStates()[palm].X_WB.translation()).norm(), 1e-9);
}

TEST_P(SimulatorOn, NanVelocityIsReportedAsSimulationFailure) {
  auto model = loadSceneString(handScene(
      "<body name='box' kind='rigid' density='500' pos='0.2 0.2 0.05'><geom type='box' size='0.1 0.1 0.1'/></body>"));
  ControlledRun run(model, GetParam());
  ASSERT_TRUE(run.run(0.05));
  BodyState s = run.sim.bodyStates()[model->body("box")];
  s.V_WB.linear.x() = std::nan("");
  run.sim.setBodyState(model->body("box"), s);
  EXPECT_FALSE(run.run(0.05));
  ASSERT_TRUE(run.sim.failure().has_value());
  EXPECT_EQ(run.sim.failure()->kind, "non_finite");
  EXPECT_NE(run.sim.failure()->message.find("simulation_failure"), std::string::npos);
  EXPECT_NE(run.sim.failure()->message.find("'box'"), std::string::npos) << run.sim.failure()->message;
  EXPECT_FALSE(run.sim.step());  // stays stopped, does not crash
}

INSTANTIATE_TEST_SUITE_P(Engines, SimulatorOn, ::testing::ValuesIn(availableEngines()),
                         [](const auto& info) { return info.param; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(SimulatorOn);

}  // namespace
}  // namespace graspsim
