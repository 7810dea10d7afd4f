#include "tracked_planner/planning/simulation_pool.h"

namespace tracked_planner::planning {

physics::Simulation& SimulationPool::forThisThread() {
  const auto id = std::this_thread::get_id();
  std::unique_lock<std::mutex> lock(mutex_);
  auto it = sims_.find(id);
  if (it != sims_.end()) return *it->second;
  lock.unlock();
  auto sim = factory_();  // slow (builds ODE bodies): outside the lock
  lock.lock();
  return *(sims_[id] = std::move(sim));
}

std::size_t SimulationPool::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sims_.size();
}

}  // namespace tracked_planner::planning
