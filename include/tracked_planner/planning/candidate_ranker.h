#pragma once

#include <atomic>
#include <limits>
#include <memory>
#include <vector>

#include <ompl/control/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include "tracked_planner/planning/candidate_controls.h"
#include "tracked_planner/planning/physics_state_space.h"
#include "tracked_planner/planning/replay_propagator.h"
#include "tracked_planner/planning/worker_pool.h"
#include "tracked_planner/traversability/heuristic.h"

namespace tracked_planner::planning {

/// @brief Shared counters the samplers update and the planner reports.
struct SearchStats {
  std::atomic<std::size_t> expansions{0};  ///< calls of the samplers
  std::atomic<double> best_h{std::numeric_limits<double>::infinity()};
};

/// @brief The heuristic step of the method: sample k controls with durations, simulate each
/// from the source step by step through the physics propagator (checking validity after every
/// step, as SpaceInformation::propagateWhileValid does, so every candidate is a real simulated
/// motion), rank the outcomes by h at their ground-contact point, keep the best.
///
/// A candidate that turns invalid is cut back to `failure_backoff` steps before its first
/// invalid state (dropped if that leaves less than the minimum duration): its last valid states
/// are already committed to the failure, and they would otherwise win the ranking, since the
/// motions that get farthest before failing (at a step too high to climb head-on, the robot
/// rears up over the edge and flips) end nearest the goal.
///
/// Controls and durations are drawn on the calling thread, so the choice depends only on the
/// seed; the k simulations may run on several workers. Unknown h ranks after every finite h;
/// when no candidate has a finite h the first valid one is kept (plain random exploration).
/// The winner's motion is handed to the ReplayPropagator, so a planner propagating the chosen
/// control itself does not simulate it again.
class CandidateRanker {
 public:
  /// @brief A ranker drawing `k` candidates per call from `candidates`, simulating them with
  /// `physics` and recording the winner in `replay` (may be null); both must outlive it.
  CandidateRanker(const ompl::control::SpaceInformation* si, const PhysicsStateSpace* space,
                  const ompl::control::StatePropagator* physics, ReplayPropagator* replay,
                  std::shared_ptr<const traversability::Heuristic> heuristic,
                  CandidateControls candidates, int k, unsigned failure_backoff,
                  std::shared_ptr<WorkerPool> workers, std::shared_ptr<SearchStats> stats);
  ~CandidateRanker();
  CandidateRanker(const CandidateRanker&) = delete;
  CandidateRanker& operator=(const CandidateRanker&) = delete;

  /// @brief The best candidate from `source`: its control into `control`, its final kept
  /// state into `dest` if not null. Returns how many propagation steps of it are kept (all
  /// valid), 0 when no candidate kept the minimum duration.
  unsigned choose(const ompl::base::State* source, ompl::control::Control* control,
                  ompl::base::State* dest);

 private:
  /// Simulates candidate i for its duration; its states (the first invalid one included)
  /// go to motions_[i]; returns how many of them it keeps (see the class comment).
  unsigned simulate(std::size_t i, const ompl::base::State* source);

  const ompl::control::SpaceInformation* si_;
  const PhysicsStateSpace* space_;
  const ompl::control::StatePropagator* physics_;
  ReplayPropagator* replay_;
  std::shared_ptr<const traversability::Heuristic> heuristic_;
  std::shared_ptr<WorkerPool> workers_;
  std::shared_ptr<SearchStats> stats_;
  CandidateControls candidates_;
  const unsigned failure_backoff_;
  ompl::RNG rng_;
  std::vector<ompl::control::Control*> controls_;
  std::vector<std::vector<ompl::base::State*>> motions_;  ///< one state per propagation step
  std::vector<unsigned> durations_;
  std::vector<unsigned> kept_steps_;
  std::vector<double> scores_;
};

}  // namespace tracked_planner::planning
