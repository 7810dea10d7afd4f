#pragma once

#include <mutex>

namespace tracked_planner::physics {

/// @brief Initialises ODE once per process and its per-thread data once per calling thread.
///
/// Every physics object calls it in its constructor, so any thread may create a Simulation.
void ensureOdeThread();

/// @brief Process-wide lock held around each world step when WorldSettings::deterministic.
///
/// QuickStep shuffles its rows with ODE's single global random seed; resetting that seed before
/// each step under this lock makes every step a pure function of the world state.
std::mutex& odeStepMutex();

}  // namespace tracked_planner::physics
