// Process-wide ODE housekeeping that every engine instance shares: library initialisation, the
// per-thread data ODE's collision code needs, and the one piece of global state that touches the
// solve (ODE's random number generator, used by dWorldQuickStep to shuffle constraint rows).
#pragma once

#include <ode/ode.h>

#include <stdexcept>

namespace graspsim {

// ODE reported an internal error (dError/dDebug). We turn ODE's abort() into this exception so a
// blown-up simulation ends one trial, not the process.
class OdeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Initialises ODE once per process and allocates ODE's per-thread data for the calling thread.
// Cheap after the first call on a thread; call it before any ODE use on a thread.
void ensureOdeForThisThread();

// dWorldQuickStep with the process-global ODE random generator set to `seed` and `seed` advanced
// to the generator's state afterwards, under a process-wide lock. Each engine thus sees its own
// random sequence, whatever other engines in other threads do.
void quickStepWithSeed(dWorldID world, dReal dt, unsigned long& seed);

}  // namespace graspsim
