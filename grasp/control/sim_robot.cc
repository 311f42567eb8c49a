#include "grasp/control/sim_robot.h"

#include "core/kinematics/ik.h"

namespace graspsim {

SimArm::SimArm(Simulator& sim, int device, int flange)
    : sim_(sim), device_(device), dofs_(sim.model().devices[device].dofs), flange_(flange) {}

VecX SimArm::jointPositions() const { return deviceDofs(sim_.model(), sim_.state(), device_); }

void SimArm::moveJoints(const VecX& q, const VecX& qd) {
  for (size_t k = 0; k < dofs_.size(); ++k) sim_.commandKinematicJoint(dofs_[k], q[k], qd[k]);
}

SimTactile::SimTactile(const SceneModel& model, const TactileSystem& tactile)
    : tactile_(tactile), by_sensor_(model.sensors.size(), nullptr) {
  for (const TactileArray& a : tactile_.arrays()) by_sensor_[a.sensor()] = &a;
}

const TactileFrame* SimTactile::frame(int sensor) const {
  if (sensor < 0 || sensor >= static_cast<int>(by_sensor_.size())) return nullptr;
  return by_sensor_[sensor] ? &by_sensor_[sensor]->frame() : nullptr;
}

}  // namespace graspsim
