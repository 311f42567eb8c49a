#include "core/kinematics/jacobian.h"

#include <algorithm>

namespace graspsim {

namespace {

// Column of the Jacobian a joint contributes to, and with which factor: an independent joint drives
// its own column; a coupled joint (q = gain * q_master + offset) moves with its master's velocity
// times gain. -1 when the joint is not one of the device's.
int dofColumn(const SceneModel& model, int device, int joint, double* factor) {
  const Joint& j = model.joints[joint];
  if (j.device != device) return -1;
  const Device& dev = model.devices[device];
  const int driver = j.mimic >= 0 ? j.mimic : joint;
  *factor = j.mimic >= 0 ? j.gain : 1.0;
  const auto it = std::find(dev.dofs.begin(), dev.dofs.end(), driver);
  return it == dev.dofs.end() ? -1 : static_cast<int>(it - dev.dofs.begin());
}

}  // namespace

MatX frameJacobian(const SceneModel& model, const SimState& state, int device, int frame, const Vec3& p_F) {
  GRASPSIM_CHECK(device >= 0 && device < static_cast<int>(model.devices.size()), "device index out of range");
  GRASPSIM_CHECK(frame >= 0 && frame < static_cast<int>(model.frames.size()), "frame index out of range");
  GRASPSIM_CHECK(state.X_WF.size() == model.frames.size(), "state.X_WF is not current (run forwardKinematics)");
  const Device& dev = model.devices[device];
  MatX J = MatX::Zero(6, static_cast<Eigen::Index>(dev.dofs.size()));
  const Vec3 p_WQ = state.X_WF[frame] * p_F;

  // Only joints between the world and the frame move it; walk up the parents.
  for (int f = frame; f > 0; f = model.frames[f].parent) {
    const Frame& fr = model.frames[f];
    if (fr.motion != FrameMotion::Joint) continue;
    double factor = 1.0;
    const int col = dofColumn(model, device, fr.joint, &factor);
    if (col < 0) continue;
    const Joint& joint = model.joints[fr.joint];
    // The axis is fixed in the child frame and unchanged by the joint's own motion, so the child's
    // current world pose gives it; a revolute joint also leaves the child origin in place.
    const Vec3 a_W = state.X_WF[f].linear() * joint.axis;
    if (joint.type == JointType::Revolute) {
      const Vec3 p_WJ = state.X_WF[f].translation();
      J.block<3, 1>(0, col) += factor * a_W.cross(p_WQ - p_WJ);
      J.block<3, 1>(3, col) += factor * a_W;
    } else {
      J.block<3, 1>(0, col) += factor * a_W;
    }
  }
  return J;
}

}  // namespace graspsim
