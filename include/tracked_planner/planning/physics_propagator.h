#pragma once

#include <atomic>
#include <memory>

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>

#include "tracked_planner/physics/health.h"
#include "tracked_planner/planning/control_layout.h"
#include "tracked_planner/planning/physics_state_space.h"
#include "tracked_planner/planning/search_stop.h"
#include "tracked_planner/planning/simulation_pool.h"

namespace tracked_planner::planning {

/// @brief Propagates a state by simulating it: restore the snapshot, command the track speeds
/// and flipper targets (as `layout` reads the control), step the ODE world for the duration,
/// snapshot the result and record its StateFlag bits.
///
/// Thread-safe: each thread simulates in its own world from the pool. A non-finite or
/// exploding input state is not simulated at all (ODE aborts on a non-finite quaternion): the
/// result is the state, flagged. Stops stepping early (flagging the result) once the state is
/// non-finite, exploding or past the chain's constraint bounds (kFlagConstraint), since nothing
/// after that can be valid, and (flagging it kFlagStopped) once the search's SearchStop fires,
/// so a cancel or the time limit never waits for a long motion or k candidates to finish.
class PhysicsPropagator : public ompl::control::StatePropagator {
 public:
  /// @brief A propagator over `space`, simulating in `pool`'s worlds, reading controls through
  /// `layout`.
  PhysicsPropagator(ompl::control::SpaceInformation* si, const PhysicsStateSpace* space,
                    std::shared_ptr<SimulationPool> pool, ControlLayout layout,
                    physics::HealthLimits limits = {});

  /// @brief See the class comment.
  void propagate(const ompl::base::State* state, const ompl::control::Control* control,
                 double duration, ompl::base::State* result) const override;

  /// @brief Simulated motions cannot be run backwards.
  bool canPropagateBackward() const override { return false; }

  /// @brief Checks `stop` (may be null; must outlive the search) before every physics step.
  void setStop(const SearchStop* stop) { stop_ = stop; }

  /// @brief Number of propagate() calls so far.
  std::size_t propagations() const { return propagations_.load(); }
  /// @brief Physics steps simulated so far.
  std::size_t physicsSteps() const { return physics_steps_.load(); }

  /// @brief StateFlag bits for the simulation's current state.
  static unsigned flagsOf(const physics::Simulation& sim, const physics::HealthLimits& limits);

 private:
  const PhysicsStateSpace* space_;
  std::shared_ptr<SimulationPool> pool_;
  ControlLayout layout_;
  physics::HealthLimits limits_;
  const SearchStop* stop_ = nullptr;
  mutable std::atomic<std::size_t> propagations_{0};
  mutable std::atomic<std::size_t> physics_steps_{0};
};

}  // namespace tracked_planner::planning
