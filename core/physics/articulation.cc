#include "core/physics/articulation.h"

#include <cmath>

#include "core/kinematics/forward.h"

namespace graspsim {

namespace {
// Pose of frame f in the frame of body b (walking the tree at the zero configuration, which is
// exact for the welded frames between them).
Pose frameInBody(const SceneModel& model, int frame, int body) {
  Pose X = Pose::Identity();
  const int body_frame = body < 0 ? 0 : model.bodies[body].frame;
  for (int f = frame; f != body_frame && f > 0; f = model.frames[f].parent) X = model.frames[f].X_PF * X;
  return X;
}

int rigidParentBody(const SceneModel& model, int body) { return model.parentBody(body); }
}  // namespace

Articulation describeArticulation(const SceneModel& model) {
  Articulation art;
  art.joint_attachment.assign(model.joints.size(), -1);
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (body.kind != BodyKind::Rigid) continue;
    const Frame& frame = model.frames[body.frame];
    const int parent = rigidParentBody(model, static_cast<int>(b));
    // The frame chain between parent body and this body's frame is welded (extra frames), so the
    // zero-configuration offset is the product of their X_PF.
    const Pose X_P_parentframe = frameInBody(model, frame.parent, parent);
    if (frame.motion == FrameMotion::Joint) {
      JointAttachment a;
      a.joint = frame.joint;
      a.parent_body = parent;
      a.child_body = static_cast<int>(b);
      a.X_PJ = X_P_parentframe * frame.X_PF;
      a.axis_J = model.joints[frame.joint].axis;
      art.joint_attachment[frame.joint] = static_cast<int>(art.joints.size());
      art.joints.push_back(a);
    } else if (frame.motion == FrameMotion::Welded) {
      art.welds.push_back({parent, static_cast<int>(b), X_P_parentframe * frame.X_PF});
    }
  }
  return art;
}

std::vector<Pose> zeroConfigurationPoses(const SceneModel& model) {
  SimState s = makeInitialState(model);
  s.q.setZero();
  forwardKinematics(model, s);
  std::vector<Pose> X_WB(model.bodies.size());
  for (size_t b = 0; b < model.bodies.size(); ++b) X_WB[b] = s.X_WF[model.bodies[b].frame];
  return X_WB;
}

double jointPositionFromPoses(const SceneModel& model, const JointAttachment& a, const Pose& X_WP, const Pose& X_WC) {
  const Pose X_JC = (X_WP * a.X_PJ).inverse() * X_WC;  // joint motion
  if (model.joints[a.joint].type == JointType::Prismatic) return X_JC.translation().dot(a.axis_J);
  const Eigen::AngleAxisd aa(X_JC.linear());
  // Signed angle about the joint axis (the rotation axis is +-axis_J up to numerical noise).
  const double s = aa.axis().dot(a.axis_J) >= 0 ? 1.0 : -1.0;
  double q = s * aa.angle();
  if (q > kPi) q -= 2 * kPi;
  if (q <= -kPi) q += 2 * kPi;
  return q;
}

double jointVelocityFromTwists(const SceneModel& model, const JointAttachment& a, const Pose& X_WP,
                               const Vec3& w_WP, const Vec3& v_WPo, const Pose& X_WC, const Vec3& w_WC,
                               const Vec3& v_WCo) {
  const Vec3 axis_W = (X_WP * a.X_PJ).linear() * a.axis_J;
  if (model.joints[a.joint].type == JointType::Revolute) return (w_WC - w_WP).dot(axis_W);
  // Velocity of the child origin relative to the point of the parent that coincides with it.
  const Vec3 v_parent_point = v_WPo + w_WP.cross(X_WC.translation() - X_WP.translation());
  return (v_WCo - v_parent_point).dot(axis_W);
}

}  // namespace graspsim
