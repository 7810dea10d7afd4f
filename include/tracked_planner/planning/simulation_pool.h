#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "tracked_planner/physics/simulation.h"

namespace tracked_planner::planning {

/// @brief One physics::Simulation per thread, built on first use from a factory.
///
/// A Simulation is used by one thread at a time; states are restored from snapshots before
/// every propagation, so which thread's world runs a propagation does not change its result.
class SimulationPool {
 public:
  using Factory = std::function<std::unique_ptr<physics::Simulation>()>;

  /// @brief A pool building its simulations with `factory`.
  explicit SimulationPool(Factory factory) : factory_(std::move(factory)) {}

  /// @brief The calling thread's simulation.
  physics::Simulation& forThisThread();

  /// @brief Simulations built so far.
  std::size_t size() const;

 private:
  Factory factory_;
  mutable std::mutex mutex_;
  std::map<std::thread::id, std::unique_ptr<physics::Simulation>> sims_;
};

}  // namespace tracked_planner::planning
