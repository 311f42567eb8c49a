#include "bench/baselines/ode/raw_ode_world.h"

namespace graspsim::raw_ode {

RawOdeWorld::RawOdeWorld(double gx, double gy, double gz, int iterations, bool hash_space) {
  static const bool init = [] {
    dInitODE2(0);
    return true;
  }();
  (void)init;
  dAllocateODEDataForThread(dAllocateMaskAll);
  world_ = dWorldCreate();
  dWorldSetGravity(world_, gx, gy, gz);
  dWorldSetQuickStepNumIterations(world_, iterations);
  dWorldSetERP(world_, 0.2);
  dWorldSetCFM(world_, 1e-10);
  dWorldSetContactSurfaceLayer(world_, 0);
  dWorldSetAutoDisableFlag(world_, 0);
  space_ = hash_space ? dHashSpaceCreate(nullptr) : dSimpleSpaceCreate(nullptr);
  group_ = dJointGroupCreate(0);
}

RawOdeWorld::~RawOdeWorld() {
  dJointGroupDestroy(group_);
  dSpaceDestroy(space_);  // and its geoms
  dWorldDestroy(world_);  // and its bodies and joints
}

void RawOdeWorld::step(double dt, dNearCallback* near, void* data) {
  dSpaceCollide(space_, data, near);
  dWorldQuickStep(world_, dt);
  dJointGroupEmpty(group_);
}

}  // namespace graspsim::raw_ode
