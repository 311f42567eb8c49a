#include "core/physics/ode/ode_joints.h"

namespace graspsim {

namespace {

// ODE's hinge stops only work inside (-pi, pi); a range reaching +-pi means no stop on that side.
void setLimits(dJointID j, const JointLimits& limits, JointType type) {
  const bool revolute = type == JointType::Revolute;
  const double lower = revolute && limits.lower <= -kPi ? -dInfinity : limits.lower;
  const double upper = revolute && limits.upper >= kPi ? dInfinity : limits.upper;
  if (revolute) {
    dJointSetHingeParam(j, dParamLoStop, lower);
    dJointSetHingeParam(j, dParamHiStop, upper);
  } else {
    dJointSetSliderParam(j, dParamLoStop, lower);
    dJointSetSliderParam(j, dParamHiStop, upper);
  }
}

}  // namespace

std::vector<OdeJoint> createOdeJoints(dWorldID world, const SceneModel& model, const Articulation& art,
                                      const std::vector<dBodyID>& bodies, const std::vector<Pose>& X_WB) {
  std::vector<OdeJoint> out;
  auto odeBody = [&](int b) { return b < 0 ? nullptr : bodies[b]; };
  for (const JointAttachment& a : art.joints) {
    const Joint& joint = model.joints[a.joint];
    const Pose X_WP = a.parent_body < 0 ? Pose::Identity() : X_WB[a.parent_body];
    const Pose X_WJ = X_WP * a.X_PJ;
    const Vec3 axis_W = X_WJ.linear() * a.axis_J;
    const Vec3 p_W = X_WJ.translation();
    dJointID j;
    if (joint.type == JointType::Revolute) {
      j = dJointCreateHinge(world, nullptr);
      dJointAttach(j, bodies[a.child_body], odeBody(a.parent_body));
      dJointSetHingeAnchor(j, p_W.x(), p_W.y(), p_W.z());
      dJointSetHingeAxis(j, axis_W.x(), axis_W.y(), axis_W.z());
    } else {
      j = dJointCreateSlider(world, nullptr);
      dJointAttach(j, bodies[a.child_body], odeBody(a.parent_body));
      dJointSetSliderAxis(j, axis_W.x(), axis_W.y(), axis_W.z());
    }
    setLimits(j, joint.limits, joint.type);
    out.push_back({j, a.parent_body, a.child_body});
  }
  for (const WeldAttachment& w : art.welds) {
    const dJointID j = dJointCreateFixed(world, nullptr);
    dJointAttach(j, bodies[w.child_body], odeBody(w.parent_body));
    dJointSetFixed(j);  // holds the current relative pose, which is X_PC at the zero configuration
    out.push_back({j, w.parent_body, w.child_body});
  }
  return out;
}

}  // namespace graspsim
