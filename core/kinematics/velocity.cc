#include "core/kinematics/velocity.h"

namespace graspsim {

namespace {

// Frame i's twist from its parent's (already in V).
Twist frameVelocity(const SceneModel& model, const SimState& state, const std::vector<Twist>& V, size_t i) {
  const Frame& f = model.frames[i];
  if (f.motion == FrameMotion::Floating) return state.V_W_floating[f.floating];
  const Twist& Vp = V[f.parent];
  const Vec3 r = state.X_WF[i].translation() - state.X_WF[f.parent].translation();
  Twist v;
  v.angular = Vp.angular;
  v.linear = Vp.linear + Vp.angular.cross(r);
  if (f.motion == FrameMotion::Joint) {
    const Joint& j = model.joints[f.joint];
    const Vec3 axis_W = state.X_WF[i].linear() * j.axis;  // the axis is fixed by its own motion
    if (j.type == JointType::Revolute) v.angular += axis_W * state.qd[f.joint];
    else v.linear += axis_W * state.qd[f.joint];
  }
  return v;
}

}  // namespace

std::vector<Twist> frameVelocities(const SceneModel& model, const SimState& state) {
  std::vector<Twist> V(model.frames.size());
  for (size_t i = 1; i < model.frames.size(); ++i) V[i] = frameVelocity(model, state, V, i);
  return V;
}

void frameVelocities(const SceneModel& model, const SimState& state, const std::vector<int>& frames, std::vector<Twist>& V) {
  V.resize(model.frames.size());
  V[0] = Twist{};
  for (int i : frames) V[i] = frameVelocity(model, state, V, static_cast<size_t>(i));
}

}  // namespace graspsim
