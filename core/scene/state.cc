#include "core/scene/state.h"

#include <algorithm>

#include "core/kinematics/forward.h"

namespace graspsim {

SimState makeInitialState(const SceneModel& model) {
  SimState s;
  const int nj = static_cast<int>(model.joints.size());
  s.q = VecX::Zero(nj);
  s.qd = VecX::Zero(nj);
  s.tau = VecX::Zero(nj);
  for (int j = 0; j < nj; ++j) s.q[j] = std::clamp(0.0, model.joints[j].limits.lower, model.joints[j].limits.upper);
  applyCouplings(model, s);
  s.X_W_floating.assign(model.num_floating, Pose::Identity());
  s.V_W_floating.assign(model.num_floating, Twist{});
  for (const auto& f : model.frames)
    if (f.motion == FrameMotion::Floating) s.X_W_floating[f.floating] = f.X_PF;  // parent is the world
  forwardKinematics(model, s);
  return s;
}

void applyCouplings(const SceneModel& model, SimState& state) {
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& joint = model.joints[j];
    if (joint.mimic < 0) continue;
    state.q[j] = joint.gain * state.q[joint.mimic] + joint.offset;
    state.qd[j] = joint.gain * state.qd[joint.mimic];
  }
}

void setFloatingPose(const SceneModel& model, SimState& state, int frame, const Pose& X_WF) {
  GRASPSIM_CHECK(frame >= 0 && frame < static_cast<int>(model.frames.size()), "frame index out of range");
  const Frame& f = model.frames[frame];
  if (f.motion != FrameMotion::Floating)
    throw InputError(f.loc, "frame '" + f.name + "' is not floating; its pose follows its parent");
  state.X_W_floating[f.floating] = X_WF;
  forwardKinematics(model, state);
}

}  // namespace graspsim
