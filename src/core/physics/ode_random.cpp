// ODE's random generator (misc.cpp) keeps one process-wide seed, and QuickStep draws from it to
// shuffle constraint rows. Worlds stepping on several threads would then interleave one
// sequence and lose reproducibility. These definitions replace ODE's generator with one seed per
// thread: libode calls them through its PLT, so the executable's definitions take precedence
// (ELF symbol interposition). odeRandomIsThreadLocal() checks that this really happened.
#include "tracked_planner/physics/ode_random.h"

#include <dlfcn.h>
#include <ode/ode.h>

#include <cstdint>

namespace {
thread_local unsigned long tl_seed = 0;
}  // namespace

extern "C" {

unsigned long dRand() {
  // The same linear congruential generator as ODE's, on a per-thread seed.
  tl_seed = (1664525UL * tl_seed + 1013904223UL) & 0xffffffffUL;
  return tl_seed;
}

unsigned long dRandGetSeed() {
  return tl_seed;
}

void dRandSetSeed(unsigned long s) {
  tl_seed = s;
}

int dRandInt(int n) {
  if (n <= 0) return 0;
  // Multiply-shift maps the 32-bit draw onto [0, n) without a modulo bias worth the name.
  const std::uint64_t r = dRand();
  return static_cast<int>((r * static_cast<std::uint64_t>(n)) >> 32);
}

dReal dRandReal() {
  return static_cast<dReal>(dRand()) / static_cast<dReal>(0xffffffffUL);
}

}  // extern "C"

namespace tracked_planner::physics {

bool odeRandomIsThreadLocal() {
  // libode resolves dRandInt through the global scope, exactly as dlsym(RTLD_DEFAULT) does.
  static const bool interposed =
      dlsym(RTLD_DEFAULT, "dRandInt") == reinterpret_cast<void*>(&dRandInt) &&
      dlsym(RTLD_DEFAULT, "dRandSetSeed") == reinterpret_cast<void*>(&dRandSetSeed);
  return interposed;
}

}  // namespace tracked_planner::physics
