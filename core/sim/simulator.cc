#include "core/sim/simulator.h"

#include <cmath>
#include <sstream>

#include "core/kinematics/forward.h"
#include "core/kinematics/velocity.h"

namespace graspsim {

Simulator::Simulator(SceneModelPtr model, const PhysicsConfig& config)
    : Simulator(model, config, makeInitialState(*model)) {}

Simulator::Simulator(SceneModelPtr model, const PhysicsConfig& config, const SimState& initial)
    : model_(std::move(model)), config_(config) {
  engine_ = createPhysicsEngine(model_, config_);
  articulation_ = describeArticulation(*model_);
  init(initial);
}

void Simulator::init(const SimState& initial) {
  const SceneModel& m = *model_;
  state_ = initial;
  applyCouplings(m, state_);
  forwardKinematics(m, state_);
  tau_cmd_ = VecX::Zero(m.joints.size());
  kin_q_ = state_.q;
  kin_qd_ = state_.qd;
  kin_pose_ = state_.X_W_floating;
  kin_twist_ = state_.V_W_floating;
  joint_is_kinematic_.assign(m.joints.size(), 0);
  for (size_t j = 0; j < m.joints.size(); ++j) {
    const int body = m.frames[m.joints[j].frame].body;
    joint_is_kinematic_[j] = body >= 0 && m.bodies[body].kind == BodyKind::Kinematic;
  }
  input_.resize(m.bodies.size());
  std::vector<int> kinematic_body_frames;
  for (const Body& b : m.bodies)
    if (b.kind == BodyKind::Kinematic) kinematic_body_frames.push_back(b.frame);
  kinematic_frames_ = framesAbove(m, kinematic_body_frames);
  next_ = state_;
  bodies_ = bodyStatesFromState(m, state_);
  engine_->setBodyStates(bodies_);
}

void Simulator::commandKinematicJoint(int joint, double q, double qd) {
  GRASPSIM_CHECK(joint >= 0 && joint < static_cast<int>(model_->joints.size()), "joint index");
  if (!joint_is_kinematic_[joint])
    throw InputError(model_->joints[joint].loc, "joint '" + model_->joints[joint].name +
                                                    "' moves a rigid body; drive it with efforts, not positions");
  kin_q_[joint] = q;
  kin_qd_[joint] = qd;
}

void Simulator::commandKinematicPose(int frame, const Pose& X_WF, const Twist& V) {
  const Frame& f = model_->frames[frame];
  if (f.motion != FrameMotion::Floating || f.body < 0 || model_->bodies[f.body].kind != BodyKind::Kinematic)
    throw InputError(f.loc, "frame '" + f.name + "' is not a floating kinematic body");
  kin_pose_[f.floating] = X_WF;
  kin_twist_[f.floating] = V;
}

void Simulator::addBodyWrench(int body, const Vec3& force_W, const Vec3& torque_W) {
  input_.force_W[body] += force_W;
  input_.torque_W[body] += torque_W;
}

void Simulator::setBodyState(int body, const BodyState& s) {
  bodies_[body] = s;
  engine_->setBodyStates(bodies_);
}

void Simulator::prepareInput() {
  const SceneModel& m = *model_;
  // Kinematic bodies: where the commands put them at the end of this step (only the frames that
  // carry them are placed: the step's hot path).
  SimState& next = next_;
  next.q = state_.q;
  next.qd = state_.qd;
  next.X_W_floating = state_.X_W_floating;
  next.V_W_floating = state_.V_W_floating;
  for (size_t j = 0; j < m.joints.size(); ++j) {
    if (!joint_is_kinematic_[j]) continue;
    next.q[j] = kin_q_[j];
    next.qd[j] = kin_qd_[j];
  }
  for (const auto& f : m.frames) {
    if (f.motion != FrameMotion::Floating || m.bodies[f.body].kind != BodyKind::Kinematic) continue;
    next.X_W_floating[f.floating] = kin_pose_[f.floating];
    next.V_W_floating[f.floating] = kin_twist_[f.floating];
  }
  applyCouplings(m, next);
  forwardKinematics(m, next, kinematic_frames_);
  frameVelocities(m, next, kinematic_frames_, next_V_);
  const std::vector<Twist>& V = next_V_;
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    if (m.bodies[b].kind != BodyKind::Kinematic) continue;
    input_.kinematic_target[b] = {next.X_WF[m.bodies[b].frame], V[m.bodies[b].frame]};
  }
  // Joint efforts (plus viscous damping) as equal and opposite body wrenches about the joint axis.
  for (const JointAttachment& a : articulation_.joints) {
    const Joint& j = m.joints[a.joint];
    const double tau = tau_cmd_[a.joint] - j.damping * state_.qd[a.joint];
    const Pose X_WP = a.parent_body >= 0 ? bodies_[a.parent_body].X_WB : Pose::Identity();
    const Vec3 axis_W = (X_WP * a.X_PJ).linear() * a.axis_J;
    auto& target = j.type == JointType::Revolute ? input_.torque_W : input_.force_W;
    target[a.child_body] += tau * axis_W;
    if (a.parent_body >= 0 && m.bodies[a.parent_body].kind == BodyKind::Rigid) target[a.parent_body] -= tau * axis_W;
  }
}

void Simulator::readBack() {
  const SceneModel& m = *model_;
  engine_->getBodyStates(bodies_);
  engine_->getContacts(contacts_);
  for (size_t j = 0; j < m.joints.size(); ++j) {
    if (!joint_is_kinematic_[j]) continue;
    state_.q[j] = kin_q_[j];
    state_.qd[j] = kin_qd_[j];
  }
  for (const JointAttachment& a : articulation_.joints) {
    const Pose X_WP = a.parent_body >= 0 ? bodies_[a.parent_body].X_WB : Pose::Identity();
    const Twist V_P = a.parent_body >= 0 ? bodies_[a.parent_body].V_WB : Twist{};
    const BodyState& c = bodies_[a.child_body];
    double q = jointPositionFromPoses(m, a, X_WP, c.X_WB);
    if (m.joints[a.joint].type == JointType::Revolute) {
      // Revolute angles come back in (-pi, pi]; keep them continuous with the previous value.
      const double prev = state_.q[a.joint];
      q += 2 * kPi * std::round((prev - q) / (2 * kPi));
    }
    state_.q[a.joint] = q;
    state_.qd[a.joint] = jointVelocityFromTwists(m, a, X_WP, V_P.angular, V_P.linear, c.X_WB, c.V_WB.angular, c.V_WB.linear);
  }
  for (const auto& f : m.frames) {
    if (f.motion != FrameMotion::Floating) continue;
    state_.X_W_floating[f.floating] = bodies_[f.body].X_WB;
    state_.V_W_floating[f.floating] = bodies_[f.body].V_WB;
  }
  state_.tau = tau_cmd_;
  forwardKinematics(m, state_);
}

void Simulator::fail(const std::string& kind, int body, const std::string& message) {
  SimulationFailure f;
  f.kind = kind;
  f.body = body;
  f.step = steps_;
  f.time = state_.time;
  std::ostringstream out;
  out << "simulation_failure at step " << steps_ << " (t = " << state_.time << " s): body '"
      << (body >= 0 ? model_->bodies[body].name : std::string("?")) << "' " << message;
  f.message = out.str();
  failure_ = f;
}

void Simulator::checkFailure() {
  const SceneModel& m = *model_;
  const FailureBounds& bounds = config_.failure;
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    if (m.bodies[b].kind != BodyKind::Rigid) continue;
    const BodyState& s = bodies_[b];
    if (!s.X_WB.matrix().allFinite() || !s.V_WB.linear.allFinite() || !s.V_WB.angular.allFinite()) {
      fail("non_finite", static_cast<int>(b), "has a non-finite pose or velocity (NaN/Inf)");
      return;
    }
    // Squared norms against squared bounds: this runs for every body every step, so the message
    // is only composed once a bound is broken.
    const double v2 = s.V_WB.linear.squaredNorm(), w2 = s.V_WB.angular.squaredNorm();
    if (v2 > bounds.max_linear_speed * bounds.max_linear_speed || w2 > bounds.max_angular_speed * bounds.max_angular_speed) {
      std::ostringstream what;
      if (v2 > bounds.max_linear_speed * bounds.max_linear_speed)
        what << "moves at " << std::sqrt(v2) << " m/s (bound " << bounds.max_linear_speed << ")";
      else
        what << "spins at " << std::sqrt(w2) << " rad/s (bound " << bounds.max_angular_speed << ")";
      fail("speed", static_cast<int>(b), what.str());
      return;
    }
  }
  for (const Contact& c : contacts_) {
    if (!(c.depth <= bounds.max_penetration)) {  // also catches NaN depth
      std::ostringstream what;
      const int other = c.body_a == -1 ? c.body_b : c.body_a;
      what << "penetrates '" << (c.body_b >= 0 ? model_->bodies[c.body_b].name : "?") << "' by " << c.depth
           << " m (bound " << bounds.max_penetration << ")";
      fail("penetration", other, what.str());
      return;
    }
  }
}

bool Simulator::step() {
  if (failure_) return false;
  if (engine_behind_) {
    engine_->setBodyStates(bodies_);
    engine_behind_ = false;
  }
  prepareInput();
  engine_->step(input_);
  input_.clearWrenches();
  state_.time += config_.dt;
  ++steps_;
  readBack();
  checkFailure();
  return !failure_;
}

bool Simulator::stepWithoutDynamics() {
  if (failure_) return false;
  const SceneModel& m = *model_;
  for (size_t j = 0; j < m.joints.size(); ++j) {
    state_.q[j] = joint_is_kinematic_[j] ? kin_q_[j] : state_.q[j];
    state_.qd[j] = joint_is_kinematic_[j] ? kin_qd_[j] : 0.0;
  }
  for (const auto& f : m.frames) {
    if (f.motion != FrameMotion::Floating) continue;
    const bool kinematic = m.bodies[f.body].kind == BodyKind::Kinematic;
    if (kinematic) state_.X_W_floating[f.floating] = kin_pose_[f.floating];
    state_.V_W_floating[f.floating] = kinematic ? kin_twist_[f.floating] : Twist{};
  }
  applyCouplings(m, state_);
  state_.tau = tau_cmd_;
  forwardKinematics(m, state_);
  bodies_ = bodyStatesFromState(m, state_);
  contacts_.clear();
  input_.clearWrenches();  // a wrench is for the next step only, and this one moves nothing
  engine_behind_ = true;
  state_.time += config_.dt;  // the same running sum as step(): the same time stamps
  ++steps_;
  return true;
}

}  // namespace graspsim
