#include "core/physics/ode/ode_runtime.h"

#include <cstdarg>
#include <cstdio>
#include <string>

namespace graspsim {

namespace {

thread_local int error_scopes = 0;  // OdeErrorScopes alive on this thread

std::string formatOdeMessage(int errnum, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  return "ODE error " + std::to_string(errnum) + ": " + text;
}

// ODE calls abort() when this returns, so inside a scope it throws instead.
void onOdeError(int errnum, const char* msg, va_list ap) {
  const std::string text = formatOdeMessage(errnum, msg, ap);
  if (error_scopes > 0) throw OdeFailure(text);
  std::fprintf(stderr, "ode: %s\n", text.c_str());
}

// Warnings stay visible, attributed to ODE.
void onOdeMessage(int errnum, const char* msg, va_list ap) {
  std::fprintf(stderr, "ode: %s\n", formatOdeMessage(errnum, msg, ap).c_str());
}

std::mutex& collisionMutex() {
  static std::mutex m;
  return m;
}

std::mutex& solveMutex() {
  static std::mutex m;
  return m;
}

bool collisionIsThreadLocal() {
  static const bool mt = dCheckConfiguration("ODE_EXT_mt_collisions") != 0;
  return mt;
}

}  // namespace

void ensureOdeForThisThread() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetErrorHandler(&onOdeError);
    dSetDebugHandler(&onOdeError);
    dSetMessageHandler(&onOdeMessage);
  });
  thread_local bool allocated = false;
  if (!allocated) {
    // Without thread-local data this fills shared globals, so it is serialised like collisions.
    // ODE frees per-thread data itself when a thread exits (dInitODE2 without manual cleanup).
    const std::lock_guard<std::mutex> lock(collisionMutex());
    if (!dAllocateODEDataForThread(dAllocateMaskAll)) throw OdeFailure("ODE could not allocate its per-thread data");
    allocated = true;
  }
}

OdeErrorScope::OdeErrorScope() { ++error_scopes; }
OdeErrorScope::~OdeErrorScope() { --error_scopes; }

std::unique_lock<std::mutex> lockOdeCollision(bool meshes) {
  if (!meshes || collisionIsThreadLocal()) return {};
  return std::unique_lock<std::mutex>(collisionMutex());
}

void quickStepWithSeed(dWorldID world, dReal dt, unsigned long& seed) {
  const std::lock_guard<std::mutex> lock(solveMutex());
  dRandSetSeed(seed);
  dWorldQuickStep(world, dt);
  seed = dRandGetSeed();
}

}  // namespace graspsim
