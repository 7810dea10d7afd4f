#pragma once

namespace tracked_planner::physics {

/// @brief True when ODE's random generator resolves to this project's per-thread one.
///
/// tp_physics defines dRand, dRandInt, dRandReal, dRandGetSeed and dRandSetSeed with a
/// thread-local seed; in an executable linked against libode they interpose ODE's own (which
/// share one process-wide seed). Only then can worlds on different threads step concurrently
/// and still reproduce bitwise; otherwise OdeWorld::step falls back to a process-wide lock.
bool odeRandomIsThreadLocal();

}  // namespace tracked_planner::physics
