#include "core/physics/ode/ode_runtime.h"

#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <string>

namespace graspsim {

namespace {

std::string formatOdeMessage(int errnum, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  return "ODE error " + std::to_string(errnum) + ": " + text;
}

// ODE calls these instead of abort(); they must not return.
void throwOdeError(int errnum, const char* msg, va_list ap) { throw OdeFailure(formatOdeMessage(errnum, msg, ap)); }

// Warnings stay visible, attributed to ODE.
void printOdeMessage(int errnum, const char* msg, va_list ap) {
  std::fprintf(stderr, "ode: %s\n", formatOdeMessage(errnum, msg, ap).c_str());
}

std::mutex& stepMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

void ensureOdeForThisThread() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetErrorHandler(&throwOdeError);
    dSetDebugHandler(&throwOdeError);
    dSetMessageHandler(&printOdeMessage);
  });
  // ODE frees this data itself when the thread exits (dInitODE2 without manual cleanup).
  thread_local bool allocated = false;
  if (!allocated) {
    if (!dAllocateODEDataForThread(dAllocateMaskAll)) throw OdeFailure("ODE could not allocate its per-thread data");
    allocated = true;
  }
}

void quickStepWithSeed(dWorldID world, dReal dt, unsigned long& seed) {
  std::lock_guard<std::mutex> lock(stepMutex());
  dRandSetSeed(seed);
  dWorldQuickStep(world, dt);
  seed = dRandGetSeed();
}

}  // namespace graspsim
