// Group 1, engine overhead: the same resting-box scenes stepped by raw Bullet / raw ODE code
// (bench/baselines/raw_boxes.h), and through graspsim's PhysicsEngine interface (same dt, iterations, friction,
// contact compliance). Raw and ours alternate in rounds; the ratio is taken per round.

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "bench/baselines/raw_boxes.h"
#include "bench/bench_common.h"
#include "core/io/scene_xml.h"
#include "core/physics/physics_engine.h"
#include "core/scene/state.h"

namespace graspsim::bench {
namespace {

using namespace raw_boxes;

// ---------------------------------------------------------------- graspsim
std::string boxesXml(int n) {
  std::ostringstream s;
  s << "<graspsim>\n<body name=\"table\" kind=\"fixed\" material=\"wood\">"
       "<geom type=\"box\" size=\"2 2 0.1\" pos=\"0 0 -0.05\"/></body>\n";
  for (int i = 0; i < n; ++i) {
    double x, y, z;
    boxPosition(i, n, x, y, z);
    s << "<body name=\"box" << i << "\" kind=\"rigid\" material=\"wood\" density=\"" << kDensity << "\" pos=\"" << x
      << " " << y << " " << z << "\"><geom type=\"box\" size=\"" << kBox << " " << kBox << " " << kBox
      << "\"/></body>\n";
  }
  s << "</graspsim>";
  return s.str();
}

class Ours {
 public:
  Ours(int n, const std::string& engine) {
    model_ = loadSceneString(boxesXml(n));
    PhysicsConfig config;
    config.engine = engine;
    config.dt = kDt;
    config.solver_iterations = kIterations;
    config.contact.stiffness = kStiffness;
    config.contact.damping_ratio = kDampingRatio;
    config.contact.margin = kMargin;
    config.contact.max_contacts_per_pair = kMaxContacts;
    engine_ = createPhysicsEngine(model_, config);
    SimState state = makeInitialState(*model_);
    bodies_ = bodyStatesFromState(*model_, state);
    engine_->setBodyStates(bodies_);
    input_.resize(model_->bodies.size());
  }
  void step(long n) {
    for (long i = 0; i < n; ++i) {
      engine_->step(input_);
      engine_->getBodyStates(bodies_);
    }
  }
  int contacts() const {
    ContactList c;
    engine_->getContacts(c);
    return static_cast<int>(c.size());
  }
  double maxSpeed() const {
    double v = 0;
    for (const auto& b : bodies_) v = std::max(v, b.V_WB.linear.norm());
    return v;
  }

 private:
  SceneModelPtr model_;
  std::unique_ptr<PhysicsEngine> engine_;
  std::vector<BodyState> bodies_;
  StepInput input_;
};

// Alternating rounds raw/ours; value = ours µs/step, plus a raw row.
void compare(const Options& o, std::vector<Row>& rows, const std::string& label, RawBoxes& raw, Ours& ours, int nbox) {
  auto fr = [&](long n) { raw.step(n); };
  auto fo = [&](long n) { ours.step(n); };
  const long nr = calibrate(fr, o.warmup_seconds() + o.run_seconds(), 50) * o.run_seconds() /
                  (o.warmup_seconds() + o.run_seconds());
  const long no = calibrate(fo, o.warmup_seconds() + o.run_seconds(), 50) * o.run_seconds() /
                  (o.warmup_seconds() + o.run_seconds());
  std::vector<double> tr, to, ratio;
  for (int r = 0; r < o.runs(); ++r) {
    const double a = timePer(fr, std::max(1L, nr)) * 1e6;
    const double b = timePer(fo, std::max(1L, no)) * 1e6;
    tr.push_back(a), to.push_back(b), ratio.push_back(b / a);
  }
  char note[160];
  std::snprintf(note, sizeof note, "%d box(es); contacts/step raw %d, ours %d; max speed raw %.1e, ours %.1e m/s", nbox,
                raw.contacts(), ours.contacts(), raw.maxSpeed(), ours.maxSpeed());
  rows.push_back({"engine", "raw " + label + ", " + std::to_string(nbox) + (nbox == 1 ? " box" : " boxes"), "us/step", Stats::of(tr), "", {},
                  note});
  rows.push_back({"engine", "graspsim " + label + ", " + std::to_string(nbox) + (nbox == 1 ? " box" : " boxes"), "us/step", Stats::of(to),
                  "ours/raw", Stats::of(ratio), note});
  std::fprintf(stderr, "  %-8s %3d boxes: raw %.1f us, ours %.1f us, ratio %.2f\n", label.c_str(), nbox,
               rows[rows.size() - 2].value.median, rows.back().value.median, rows.back().ratio.median);
}

}  // namespace

void runEngineGroup(const Options& o, std::vector<Row>& rows) {
  for (int n : {1, 10, 100}) {
    {
      auto raw = makeRawBulletBoxes(n);
      Ours ours(n, "bullet");
      compare(o, rows, "bullet", *raw, ours, n);
    }
    {
      auto raw = makeRawOdeBoxes(n, /*hash_space=*/false);
      Ours ours(n, "ode");
      compare(o, rows, "ode", *raw, ours, n);
    }
  }
  if (!o.quick) {  // ODE's hash space instead of the simple space graspsim uses, 100 boxes
    auto raw = makeRawOdeBoxes(100, /*hash_space=*/true);
    Ours ours(100, "ode");
    compare(o, rows, "ode (raw: dHashSpace)", *raw, ours, 100);
  }
}

}  // namespace graspsim::bench
