#include "core/kinematics/forward.h"

namespace graspsim {

Pose jointMotion(const Joint& joint, double q) {
  Pose X = Pose::Identity();
  if (joint.type == JointType::Revolute) X.linear() = axisAngle(joint.axis, q);
  else X.translation() = joint.axis * q;
  return X;
}

static Pose localPose(const SceneModel& model, const SimState& state, const Frame& f) {
  switch (f.motion) {
    case FrameMotion::Welded: return f.X_PF;
    case FrameMotion::Joint: return f.X_PF * jointMotion(model.joints[f.joint], state.q[f.joint]);
    case FrameMotion::Floating: return state.X_W_floating[f.floating];
  }
  return f.X_PF;
}

void forwardKinematics(const SceneModel& model, SimState& state) {
  GRASPSIM_CHECK(state.q.size() == static_cast<Eigen::Index>(model.joints.size()), "state does not match model (joints)");
  GRASPSIM_CHECK(state.X_W_floating.size() == static_cast<size_t>(model.num_floating),
                 "state does not match model (floating frames)");
  state.X_WF.resize(model.frames.size());
  state.X_WF[0] = Pose::Identity();
  for (size_t i = 1; i < model.frames.size(); ++i) {
    const Frame& f = model.frames[i];
    state.X_WF[i] = state.X_WF[f.parent] * localPose(model, state, f);
  }
}

void forwardKinematics(const SceneModel& model, SimState& state, const std::vector<int>& frames) {
  GRASPSIM_CHECK(state.X_WF.size() == model.frames.size(), "state does not match model (frames)");
  state.X_WF[0] = Pose::Identity();
  for (int i : frames) state.X_WF[i] = state.X_WF[model.frames[i].parent] * localPose(model, state, model.frames[i]);
}

std::vector<int> framesAbove(const SceneModel& model, const std::vector<int>& frames) {
  std::vector<char> needed(model.frames.size(), 0);
  for (int f : frames)
    for (int i = f; i > 0 && !needed[i]; i = model.frames[i].parent) needed[i] = 1;
  std::vector<int> out;
  for (size_t i = 1; i < needed.size(); ++i)
    if (needed[i]) out.push_back(static_cast<int>(i));
  return out;
}

Pose framePose(const SceneModel& model, const SimState& state, int frame) {
  Pose X = Pose::Identity();
  for (int i = frame; i > 0; i = model.frames[i].parent) X = localPose(model, state, model.frames[i]) * X;
  return X;
}

}  // namespace graspsim
