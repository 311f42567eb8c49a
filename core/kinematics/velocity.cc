#include "core/kinematics/velocity.h"

namespace graspsim {

std::vector<Twist> frameVelocities(const SceneModel& model, const SimState& state) {
  std::vector<Twist> V(model.frames.size());
  for (size_t i = 1; i < model.frames.size(); ++i) {
    const Frame& f = model.frames[i];
    if (f.motion == FrameMotion::Floating) {
      V[i] = state.V_W_floating[f.floating];
      continue;
    }
    const Twist& Vp = V[f.parent];
    const Vec3 r = state.X_WF[i].translation() - state.X_WF[f.parent].translation();
    V[i].angular = Vp.angular;
    V[i].linear = Vp.linear + Vp.angular.cross(r);
    if (f.motion == FrameMotion::Joint) {
      const Joint& j = model.joints[f.joint];
      const Vec3 axis_W = state.X_WF[i].linear() * j.axis;  // the axis is fixed by its own motion
      if (j.type == JointType::Revolute) V[i].angular += axis_W * state.qd[f.joint];
      else V[i].linear += axis_W * state.qd[f.joint];
    }
  }
  return V;
}

}  // namespace graspsim
