#pragma once

#include <mutex>

namespace tracked_planner::physics {

/// @brief Initialises ODE once per process and its per-thread data once per calling thread.
///
/// Every physics object calls it in its constructor, so any thread may create a Simulation.
void ensureOdeThread();

/// @brief Process-wide lock held around each deterministic world step when ODE's generator is
/// not the per-thread one (see ode_random.h).
///
/// QuickStep shuffles its rows with ODE's random seed; if that seed is global, resetting it
/// before each step under this lock keeps every step a pure function of the world state.
std::mutex& odeStepMutex();

}  // namespace tracked_planner::physics
