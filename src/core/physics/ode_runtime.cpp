#include "tracked_planner/physics/ode_runtime.h"

#include <ode/ode.h>

namespace tracked_planner::physics {

void ensureOdeThread() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  // ODE keeps per-thread collision caches; allocate them for each thread that uses it.
  thread_local bool thread_ready = false;
  if (!thread_ready) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    thread_ready = true;
  }
}

std::mutex& odeStepMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace tracked_planner::physics
