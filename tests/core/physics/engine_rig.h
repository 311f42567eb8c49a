// Test rig shared by the physics tests: one engine (by name) on an inline scene, stepped with the
// test's inputs; kinematic bodies stay where they are unless given a twist with moveKinematic().
// Also the scene snippets more than one test file uses.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/io/scene_xml.h"
#include "core/kinematics/forward.h"
#include "core/physics/articulation.h"
#include "core/physics/physics_engine.h"
#include "core/scene/state.h"

namespace graspsim::test {

inline const std::string kObjects = std::string(GRASPSIM_ASSET_DIR) + "/objects";

inline const char* kTable = R"(<body name="table" kind="fixed" material="wood">
  <geom type="box" size="1 1 0.1" pos="0 0 -0.05"/>
</body>)";
inline const char* kNoGravity = R"(<gravity value="0 0 0"/>)";

// An off-centre COM with rotated principal axes (non-diagonal inertia in the body frame).
inline const char* kSkewBody = R"(<body name="skew" kind="rigid" pos="0.1 0.2 0.5" rpy="0.3 -0.2 0.7">
  <inertial mass="0.7" com="0.03 -0.02 0.05" inertia="0.004 0.003 0.002 0.0005 -0.0003 0.0002"/>
  <geom type="box" size="0.08 0.06 0.04"/>
</body>)";

// A chain hanging from a fixed support, with a revolute and a prismatic joint, neither axis aligned
// with the world, and a hinge on the world itself; limits asymmetric so each side can be told apart.
inline const char* kChain = R"(<body name="support" kind="fixed" pos="0 0 1"><geom type="box" size="0.02 0.02 0.02"/></body>
  <body name="arm" kind="rigid" parent="support" pos="0.05 0 0" rpy="0.2 0.4 0.1" density="1000">
    <joint name="hinge" type="revolute" axis="0.6 0 0.8" lower="-1" upper="0.8"/>
    <geom type="capsule" radius="0.01" length="0.1" pos="0 0 0.05"/>
    <body name="slider" kind="rigid" pos="0 0 0.12" rpy="0 0.3 0" density="1000">
      <joint name="slide" type="prismatic" axis="0 0.6 0.8" lower="-0.03" upper="0.05"/>
      <geom type="box" size="0.02 0.02 0.02"/>
    </body>
  </body>
  <body name="free_hinge" kind="rigid" pos="0.5 0 1" density="1000">
    <joint name="world_hinge" type="revolute" axis="0 1 0" lower="-2" upper="1.5"/>
    <geom type="box" size="0.1 0.02 0.02" pos="0.05 0 0"/>
  </body>)";

inline std::string scene(const std::string& inner) { return "<graspsim>\n" + inner + "\n</graspsim>"; }

inline PhysicsConfig withDt(double dt) {
  PhysicsConfig c;
  c.dt = dt;
  return c;
}

// Skips the test when `engine` is not compiled in.
#define GRASPSIM_SKIP_UNLESS_ENGINE(engine)                                                   \
  do {                                                                                        \
    const auto names_ = ::graspsim::availableEngines();                                      \
    if (std::find(names_.begin(), names_.end(), engine) == names_.end())                     \
      GTEST_SKIP() << engine << " backend not built";                                         \
  } while (0)

inline bool identical(const std::vector<BodyState>& a, const std::vector<BodyState>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(a[i].X_WB.data(), b[i].X_WB.data(), sizeof(double) * 16) != 0 ||
        std::memcmp(a[i].V_WB.linear.data(), b[i].V_WB.linear.data(), sizeof(double) * 3) != 0 ||
        std::memcmp(a[i].V_WB.angular.data(), b[i].V_WB.angular.data(), sizeof(double) * 3) != 0)
      return false;
  return true;
}

class EngineRig {
 public:
  EngineRig(const std::string& engine, const std::string& xml, PhysicsConfig config = {}, const std::string& base = kObjects)
      : EngineRig(engine, loadSceneString(xml, "<test>", base), config) {}
  EngineRig(const std::string& engine, SceneModelPtr model, PhysicsConfig config)
      : EngineRig(model, createPhysicsEngine(model, named(engine, config))) {}
  // A rig around an engine made for `model` elsewhere (a backend's own factory, with its options).
  EngineRig(SceneModelPtr model, std::unique_ptr<PhysicsEngine> engine) : model_(std::move(model)), engine_(std::move(engine)) {
    state_ = makeInitialState(*model_);
    input_.resize(model_->bodies.size());
    velocity_.assign(model_->bodies.size(), Twist{});
    moving_.assign(model_->bodies.size(), false);
    reset();
  }
  // Recomputes body states from sim() (after changing q), teleports the engine there and makes
  // those poses the kinematic bodies' targets.
  void reset() {
    forwardKinematics(*model_, state_);
    bodies_ = bodyStatesFromState(*model_, state_);
    engine_->setBodyStates(bodies_);
    for (size_t b = 0; b < bodies_.size(); ++b) input_.kinematic_target[b] = bodies_[b];
  }
  // Kinematic body `name` moves with this constant twist (about its own origin) from now on.
  void moveKinematic(const std::string& name, const Twist& v) {
    velocity_[body(name)] = v;
    moving_[body(name)] = true;
  }
  void step(int n = 1) {
    const double dt = engine_->config().dt;
    for (int i = 0; i < n; ++i) {
      for (size_t b = 0; b < bodies_.size(); ++b) {
        if (!moving_[b]) continue;
        BodyState& t = input_.kinematic_target[b];
        t = bodies_[b];
        const Twist& v = velocity_[b];
        t.X_WB.translation() += v.linear * dt;
        if (v.angular.norm() > 0) t.X_WB.linear() = axisAngle(v.angular.normalized(), v.angular.norm() * dt) * t.X_WB.linear();
        t.V_WB = v;
      }
      engine_->step(input_);
      engine_->getBodyStates(bodies_);
      time_ += dt;
    }
  }
  void run(double seconds) { step(static_cast<int>(std::lround(seconds / engine_->config().dt))); }

  int body(const std::string& name) const { return model_->body(name); }
  const BodyState& state(const std::string& name) const { return bodies_[body(name)]; }
  double mass(const std::string& name) const { return model_->bodies[body(name)].mass.mass; }
  double weight(const std::string& name) const { return mass(name) * 9.81; }
  double time() const { return time_; }
  ContactList contacts() const {
    ContactList c;
    engine_->getContacts(c);
    return c;
  }
  // Net contact force on body `name` (sum over its contacts, either side).
  Vec3 contactForceOn(const std::string& name) const {
    Vec3 f = Vec3::Zero();
    for (const Contact& c : contacts()) {
      if (c.body_b == body(name)) f += c.force_on_b();
      if (c.body_a == body(name)) f -= c.force_on_b();
    }
    return f;
  }
  const JointAttachment& attachment(const std::string& joint) const {
    return articulation_.joints[articulation_.joint_attachment[model_->joint(joint)]];
  }
  double jointPosition(const std::string& joint) const {
    const JointAttachment& a = attachment(joint);
    return jointPositionFromPoses(*model_, a, parentPose(a), bodies_[a.child_body].X_WB);
  }
  double jointVelocity(const std::string& joint) const {
    const JointAttachment& a = attachment(joint);
    const BodyState P = a.parent_body < 0 ? BodyState{} : bodies_[a.parent_body];
    const BodyState& C = bodies_[a.child_body];
    return jointVelocityFromTwists(*model_, a, P.X_WB, P.V_WB.angular, P.V_WB.linear, C.X_WB, C.V_WB.angular,
                                   C.V_WB.linear);
  }
  Vec3 jointAxis(const std::string& joint) const {
    const JointAttachment& a = attachment(joint);
    return (parentPose(a) * a.X_PJ).linear() * a.axis_J;
  }
  // Lowest point of a body's mesh geometries in the world.
  double lowestMeshPoint(const std::string& name) const {
    double z = std::numeric_limits<double>::infinity();
    for (const Geometry& g : model_->bodies[body(name)].geometries)
      if (const auto* m = std::get_if<MeshShape>(&g.shape))
        for (const Vec3& v : m->mesh->vertices) z = std::min(z, (state(name).X_WB * g.X_BG * v).z());
    return z;
  }

  const SceneModel& model() const { return *model_; }
  const SceneModelPtr& modelPtr() const { return model_; }
  PhysicsEngine& engine() { return *engine_; }
  SimState& sim() { return state_; }
  StepInput& input() { return input_; }
  std::vector<BodyState>& bodies() { return bodies_; }

 private:
  static PhysicsConfig named(const std::string& engine, PhysicsConfig config) {
    config.engine = engine;
    return config;
  }
  Pose parentPose(const JointAttachment& a) const { return a.parent_body < 0 ? Pose::Identity() : bodies_[a.parent_body].X_WB; }

  SceneModelPtr model_;
  Articulation articulation_ = describeArticulation(*model_);
  std::unique_ptr<PhysicsEngine> engine_;
  SimState state_;
  std::vector<BodyState> bodies_;
  StepInput input_;
  std::vector<Twist> velocity_;
  std::vector<bool> moving_;
  double time_ = 0;
};

}  // namespace graspsim::test
