// Process-wide ODE housekeeping that every engine instance shares: library initialisation, the
// per-thread data ODE needs, error handling, and the locks around ODE's process-global state.
//
// Debian's ODE 0.16 is built without thread-local collision data (dGetConfiguration() lacks
// ODE_EXT_mt_collisions): its trimesh colliders are shared by all threads, and two threads
// colliding meshes at once crash. Its random generator (dRand, used by dWorldQuickStep to shuffle
// constraint rows) is process-global too. Two locks therefore serialise collision and solving
// separately, so two engines in two threads still overlap one's collision with the other's solve.
#pragma once

#include <ode/ode.h>

#include <mutex>
#include <stdexcept>

namespace graspsim {

// ODE reported an error (dError/dDebug) while an OdeErrorScope was active on the thread.
class OdeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Initialises ODE once per process and allocates ODE's data for the calling thread. Cheap after
// the first call on a thread; call it before any ODE use on a thread.
void ensureOdeForThisThread();

// While one is alive on a thread, ODE errors on that thread throw OdeFailure instead of aborting
// the process. Outside (e.g. in destructors, where throwing cannot work) ODE still aborts.
class OdeErrorScope {
 public:
  OdeErrorScope();
  ~OdeErrorScope();
  OdeErrorScope(const OdeErrorScope&) = delete;
  OdeErrorScope& operator=(const OdeErrorScope&) = delete;
};

// Lock to hold while creating, colliding or destroying trimesh geoms. It does not lock when ODE has
// thread-local collision data, or when `meshes` is false: ODE's primitive colliders use no shared
// state.
std::unique_lock<std::mutex> lockOdeCollision(bool meshes = true);

// dWorldQuickStep with ODE's global random generator set to `seed` and `seed` advanced to the
// generator's state afterwards, under a process-wide lock: each engine sees its own random
// sequence whatever other engines in other threads do.
void quickStepWithSeed(dWorldID world, dReal dt, unsigned long& seed);

}  // namespace graspsim
