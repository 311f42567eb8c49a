// The plain ODE world the raw benchmark baselines (raw_boxes_ode.cc, raw_hand_ode.cc) share:
// stock ODE calls only, with the world settings of graspsim's backend
// (core/physics/ode/ode_engine.cc, configureWorld): joints stiff (erp 0.2, cfm 1e-10), no
// surface layer, no auto-disable, QuickStep with the given iterations.
#pragma once

#include <ode/ode.h>

namespace graspsim::raw_ode {

class RawOdeWorld {
 public:
  RawOdeWorld(double gx, double gy, double gz, int iterations, bool hash_space = false);
  ~RawOdeWorld();
  RawOdeWorld(const RawOdeWorld&) = delete;
  RawOdeWorld& operator=(const RawOdeWorld&) = delete;

  // One step: collide the space with `near` (which creates contact joints in contactGroup()),
  // QuickStep by dt, and drop the step's contact joints.
  void step(double dt, dNearCallback* near, void* data);

  dWorldID world() const { return world_; }
  dSpaceID space() const { return space_; }
  dJointGroupID contactGroup() const { return group_; }

 private:
  dWorldID world_;
  dSpaceID space_;
  dJointGroupID group_;
};

}  // namespace graspsim::raw_ode
