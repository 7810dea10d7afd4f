#pragma once

#include <memory>
#include <vector>

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>

namespace tracked_planner::planning {

/// @brief The planner's state propagator: replays the motion the candidate ranker just
/// simulated instead of simulating it a second time, and simulates everything else.
///
/// KPIECE1, EST and PDST take a control from their ControlSampler and then propagate it
/// themselves, step by step. The heuristic sampler has already simulated that control to rank
/// it, and the physics is deterministic, so the planner would recompute bitwise the same
/// states: k + 1 simulations per expansion where k suffice (twice the work for k = 1). A step
/// is replayed only when its source state and control are bitwise those recorded; anything
/// else goes to the physics.
///
/// Not thread-safe by design: only the planner's own thread uses it (the ranker's workers
/// simulate through the physics propagator directly).
class ReplayPropagator : public ompl::control::StatePropagator {
 public:
  /// @brief Replays for `si`, simulating through `physics`.
  ReplayPropagator(ompl::control::SpaceInformation* si,
                   std::shared_ptr<const ompl::control::StatePropagator> physics);

  /// @brief A recorded step, or a simulation through the physics propagator.
  void propagate(const ompl::base::State* state, const ompl::control::Control* control,
                 double duration, ompl::base::State* result) const override;

  /// @brief Simulated motions cannot be run backwards.
  bool canPropagateBackward() const override { return false; }

  /// @brief Records a motion of one propagation step per state: `steps[i]` follows from
  /// `control` applied to `source` (i = 0) or to `steps[i - 1]`. `source` is copied, the step
  /// states are borrowed until the next record() or forget(); the next propagate() calls may
  /// replay them in order.
  void record(const ompl::base::State* source, const ompl::control::Control* control,
              const std::vector<ompl::base::State*>& steps, std::size_t count);

  /// @brief Drops the recorded motion.
  void forget();

  /// @brief Steps served from the record so far.
  std::size_t replayedSteps() const { return replayed_; }

 private:
  bool bitwiseEqual(const ompl::base::State* a, const double* b) const;

  std::shared_ptr<const ompl::control::StatePropagator> physics_;
  std::vector<double> source_;  ///< values of the recorded motion's source state
  std::vector<double> control_;
  std::vector<ompl::base::State*> steps_;
  mutable std::size_t cursor_ = 0;
  mutable std::size_t replayed_ = 0;
};

}  // namespace tracked_planner::planning
