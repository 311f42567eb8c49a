// Engine group, grasp scene: the SDH closing on a block (bench/bench_hand.h), stepped through
// graspsim (Simulator + PdController, as a trial does), by raw Bullet and raw ODE code
// (bench/baselines/raw_hand.h) and by MuJoCo (bench/mujoco_reference.cc). Each side runs whole
// episodes from a fresh build (the build is not timed); the sides alternate episode by episode and
// ratios are taken per round, so drifting machine load hits all sides alike.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>

#include "bench/baselines/raw_hand.h"
#include "bench/bench_common.h"
#include "bench/bench_hand.h"
#include "core/io/scene_xml.h"
#include "core/kinematics/forward.h"
#include "core/sim/simulator.h"

namespace graspsim::bench {

namespace {
constexpr double kOpen = -0.4;     // [rad] proximal joints at the start (distal ones at -kOpen: vertical)
constexpr double kClosed = 0.05;   // [rad] proximal reference at the end: past the block's faces (~-0.07)
constexpr double kRamp = 0.25;     // [s] reference ramp
constexpr double kEpisode = 0.40;  // [s] ramp, then squeeze and hold
constexpr double kLiftHeight = 0.10;  // [m] the close-lift-hold episode, after the close
constexpr double kLiftSpeed = 0.05;   // [m/s]
constexpr double kHold = 1.0;         // [s] at the top
const char* const kFingers[] = {"sdh_f1", "sdh_f2", "sdh_thumb"};
}  // namespace

namespace {
// A scene of bench/ with the hand open, episode of `seconds`.
GraspScene loadGraspScene(const std::string& file, double seconds) {
  GraspScene s;
  s.model = loadScene(std::string(GRASPSIM_BENCH_DIR) + "/" + file);
  const SceneModel& m = *s.model;
  s.device = m.device("sdh");
  s.object = m.body("block");
  s.table = m.body("table");
  s.steps = static_cast<long>(std::lround(seconds / s.config.dt));
  s.initial = makeInitialState(m);
  for (const char* f : kFingers) {
    const int proximal = m.joint(std::string(f) + "_proximal_joint"), distal = m.joint(std::string(f) + "_distal_joint");
    s.initial.q[proximal] = kOpen;
    s.initial.q[distal] = -kOpen;
    s.fingers.push_back(proximal);
    s.fingers.push_back(distal);
  }
  forwardKinematics(m, s.initial);
  return s;
}
}  // namespace

GraspScene GraspScene::load() { return loadGraspScene("sdh_grasp.xml", kEpisode); }

GraspScene GraspScene::loadLift() {
  GraspScene s = loadGraspScene("sdh_grasp_lift.xml", kEpisode + kLiftHeight / kLiftSpeed + kHold);
  s.palm = s.model->body("sdh_palm");
  s.X_W_palm0 = s.initial.X_WF[s.model->bodies[s.palm].frame];
  s.lift_start = kEpisode;
  s.lift_height = kLiftHeight;
  s.lift_speed = kLiftSpeed;
  return s;
}

Pose GraspScene::palmPose(double t) const {
  Pose X = X_W_palm0;
  X.translation().z() += std::clamp((t - lift_start) * lift_speed, 0.0, lift_height);
  return X;
}

Vec3 GraspScene::palmVelocity(double t) const {
  const bool rising = t >= lift_start && t < lift_start + lift_height / lift_speed;
  return Vec3(0, 0, rising ? lift_speed : 0);
}

PdController GraspScene::controller() const {
  PdController pd = PdController::forDevice(*model, device, PdGains{}, config.dt);
  pd.holdCurrent(initial);
  return pd;
}

void GraspScene::setReferences(PdController& pd, double t) const {
  const double f = std::min(1.0, t / kRamp);
  const double q = kOpen + f * (kClosed - kOpen);
  for (size_t i = 0; i < fingers.size(); i += 2) {
    pd.setReference(fingers[i], q);
    pd.setReference(fingers[i + 1], -q);  // distal link stays parallel to the palm normal
  }
}

namespace {

// graspsim: the Simulator on one of its engines, as grasp/trial/trial.cc drives it.
class OursSide : public GraspSide {
 public:
  OursSide(const GraspScene& s, const std::string& engine)
      : scene_(s), sim_(s.model, configFor(s.config, engine), s.initial), pd_(s.controller()) {}
  void step() override {
    scene_.setReferences(pd_, sim_.time());
    if (scene_.palm >= 0) {  // the pose at the end of the step, as the trial's arm commands it
      const double t = sim_.time() + sim_.dt();
      sim_.commandKinematicPose(scene_.model->bodies[scene_.palm].frame, scene_.palmPose(t), {scene_.palmVelocity(t), Vec3::Zero()});
    }
    VecX& tau = sim_.jointEfforts();
    tau.setZero();
    pd_.computeEfforts(sim_.state(), tau);
    sim_.step();
  }
  GraspEnd end() const override {
    GraspEnd e;
    e.q = sim_.state().q;
    for (const Contact& c : sim_.contacts()) {
      const int other = c.body_a == scene_.object ? c.body_b : c.body_b == scene_.object ? c.body_a : scene_.table;
      e.hand_contacts += other != scene_.table;
    }
    e.object_com = sim_.bodyStates()[scene_.object].X_WB * scene_.model->bodies[scene_.object].mass.com;
    if (scene_.palm >= 0) e.palm_origin = sim_.bodyStates()[scene_.palm].X_WB.translation();
    return e;
  }

 private:
  static PhysicsConfig configFor(PhysicsConfig c, const std::string& engine) {
    c.engine = engine;
    return c;
  }
  const GraspScene& scene_;
  Simulator sim_;
  PdController pd_;
};

// Raw Bullet or ODE: the same controller on the engine's own joint readings.
class RawSide : public GraspSide {
 public:
  RawSide(const GraspScene& s, const std::string& engine) : scene_(s), pd_(s.controller()), state_(s.initial) {
    raw_ = engine == "bullet" ? makeRawBulletScene(*s.model, s.config, s.initial) : makeRawOdeScene(*s.model, s.config, s.initial);
    tau_ = VecX::Zero(s.model->joints.size());
    raw_->jointStates(state_.q, state_.qd);
    // The raw joints must read the model's convention (angle sign and zero) from the start.
    if ((state_.q - s.initial.q).cwiseAbs().maxCoeff() > 1e-6)
      throw std::runtime_error("raw " + engine + " joint angles disagree with the model's at the start");
  }
  void step() override {
    scene_.setReferences(pd_, t_);
    tau_.setZero();
    pd_.computeEfforts(state_, tau_);
    raw_->step(tau_);
    raw_->jointStates(state_.q, state_.qd);
    t_ += scene_.config.dt;
  }
  GraspEnd end() const override {
    const int hand = raw_->contacts(scene_.object) - raw_->contacts(scene_.object, scene_.table);
    return {state_.q, hand, raw_->comPosition(scene_.object)};
  }

 private:
  const GraspScene& scene_;
  PdController pd_;
  SimState state_;
  VecX tau_;
  double t_ = 0;
  std::unique_ptr<RawArticulatedScene> raw_;
};

}  // namespace

std::unique_ptr<GraspSide> makeGraspsimSide(const GraspScene& scene, const std::string& engine) {
  return std::make_unique<OursSide>(scene, engine);
}

namespace {

struct Side {
  std::string name;
  std::function<std::unique_ptr<GraspSide>()> make;
  std::vector<double> us;  // per round [us/step]
  GraspEnd end;            // of the last episode
};

// One warm-up episode per side, then o.runs() rounds of one episode per side.
void runRounds(const Options& o, const GraspScene& scene, std::vector<Side>& sides) {
  for (int r = -1; r < o.runs(); ++r)
    for (Side& side : sides) {
      std::unique_ptr<GraspSide> s = side.make();
      const auto t0 = Clock::now();
      for (long k = 0; k < scene.steps; ++k) s->step();
      const double us = secondsSince(t0) / scene.steps * 1e6;
      if (r >= 0) side.us.push_back(us);
      side.end = s->end();
    }
}

std::vector<double> ratios(const Side& num, const Side& den) {
  std::vector<double> r;
  for (size_t i = 0; i < num.us.size(); ++i) r.push_back(num.us[i] / den.us[i]);
  return r;
}

// The sanity check of a side: does it grasp? Contacts on the block, finger angles, block motion.
std::string endNote(const GraspScene& scene, const Side& side) {
  const Vec3 start = scene.initial.X_WF[scene.model->bodies[scene.object].frame] * scene.model->bodies[scene.object].mass.com;
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << side.name << ": " << side.end.hand_contacts << " hand-block contacts, q prox/dist";
  for (int j : scene.fingers) s << " " << side.end.q[j];
  s.precision(1);
  s << ", block moved " << 1e3 * (side.end.object_com - start).norm() << " mm";
  return s.str();
}

}  // namespace

void runHandRows(const Options& o, std::vector<Row>& rows) {
  const GraspScene scene = GraspScene::load();
  std::vector<Side> sides;
  for (const char* engine : {"bullet", "ode"}) {
    sides.push_back({std::string("raw ") + engine, [&scene, engine] { return std::make_unique<RawSide>(scene, engine); }, {}, {}});
    sides.push_back({std::string("graspsim ") + engine, [&scene, engine] { return std::make_unique<OursSide>(scene, engine); }, {}, {}});
  }
  // MuJoCo reads the scene from an MJCF file written next to the benchmark's output.
  const std::string mjcf = o.out.empty() ? (std::filesystem::temp_directory_path() / "graspsim_bench_sdh_grasp.mjcf.xml").string()
                                         : o.out + ".sdh_grasp.mjcf.xml";
  std::string why;
  if (writeMujocoScene(scene, mjcf, why)) {
    sides.push_back({"MuJoCo", [&scene, mjcf] { return makeMujocoSide(scene, mjcf); }, {}, {}});
  } else {
    std::fprintf(stderr, "  %s\n", why.c_str());
  }
  // graspsim's own MuJoCo backend against that raw MuJoCo, when both are there.
  const std::vector<std::string> engines = availableEngines();
  if (sides.size() == 5 && std::count(engines.begin(), engines.end(), "mujoco"))
    sides.push_back({"graspsim mujoco", [&scene] { return std::make_unique<OursSide>(scene, "mujoco"); }, {}, {}});
  runRounds(o, scene, sides);

  const std::string what = ", SDH closing on a block";
  for (int e = 0; e < 2; ++e) {
    const Side &raw = sides[2 * e], &ours = sides[2 * e + 1];
    const std::string note = endNote(scene, raw) + "; " + endNote(scene, ours);
    rows.push_back({"engine", raw.name + what, "us/step", Stats::of(raw.us), "", {}, note});
    rows.push_back({"engine", ours.name + what, "us/step", Stats::of(ours.us), "ours/raw", Stats::of(ratios(ours, raw)), note});
    std::fprintf(stderr, "  %-8s SDH grasp: raw %.1f us, ours %.1f us, ratio %.2f\n", e == 0 ? "bullet" : "ode",
                 rows[rows.size() - 2].value.median, rows.back().value.median, rows.back().ratio.median);
  }
  if (sides.size() >= 5) {
    const Side& mj = sides[4];
    for (int e = 0; e < 2; ++e) {
      const Side& ours = sides[2 * e + 1];
      const std::string note = endNote(scene, mj) + "; " + endNote(scene, ours) + "; MuJoCo " + mujocoVersion() + ", MJCF " + mjcf;
      if (e == 0) rows.push_back({"engine", "MuJoCo" + what, "us/step", Stats::of(mj.us), "graspsim bullet/MuJoCo", Stats::of(ratios(ours, mj)), note});
      else rows.push_back({"engine", "graspsim ode vs MuJoCo" + what, "us/step", Stats::of(ours.us), "graspsim ode/MuJoCo", Stats::of(ratios(ours, mj)), note});
      std::fprintf(stderr, "  MuJoCo SDH grasp: %.1f us; %s/MuJoCo %.2f\n", Stats::of(mj.us).median, ours.name.c_str(), rows.back().ratio.median);
    }
  }
  if (sides.size() == 6) {
    const Side &mj = sides[4], &ours = sides[5];
    rows.push_back({"engine", ours.name + what, "us/step", Stats::of(ours.us), "ours/raw MuJoCo", Stats::of(ratios(ours, mj)),
                    endNote(scene, mj) + "; " + endNote(scene, ours)});
    std::fprintf(stderr, "  mujoco   SDH grasp: raw %.1f us, ours %.1f us, ratio %.2f\n", Stats::of(mj.us).median,
                 rows.back().value.median, rows.back().ratio.median);
  }
}

}  // namespace graspsim::bench
