#pragma once

#include <memory>

#include <ompl/control/ControlSampler.h>
#include <ompl/control/DirectedControlSampler.h>

#include "tracked_planner/planning/candidate_ranker.h"

namespace tracked_planner::planning {

// Samplers borrow the ranker: the planning call owns it and outlives every sampler, and a
// shared owner inside the OMPL allocators would outlive the SpaceInformation it frees into.

/// @brief The ranker as the state-dependent ControlSampler that KPIECE1, EST and PDST draw
/// from (sampleNext, then sampleStepCount for the same expansion).
class HeuristicControlSampler : public ompl::control::ControlSampler {
 public:
  /// @brief A sampler choosing through `ranker`.
  HeuristicControlSampler(const ompl::control::ControlSpace* space, CandidateRanker* ranker);

  /// @brief A uniform control (no state to rank from).
  void sample(ompl::control::Control* control) override;
  /// @brief The best of k simulated candidates from `state`.
  void sampleNext(ompl::control::Control* control, const ompl::control::Control* previous,
                  const ompl::base::State* state) override;
  /// @brief The duration of the control chosen by the last sampleNext(), once.
  unsigned int sampleStepCount(unsigned int min_steps, unsigned int max_steps) override;

 private:
  CandidateRanker* ranker_;
  ompl::control::ControlSamplerPtr uniform_;
  unsigned chosen_steps_ = 0;
};

/// @brief The ranker as the DirectedControlSampler that RRT and SST use; the target state is
/// ignored: the heuristic, not the sampled target, says where to go.
class HeuristicDirectedControlSampler : public ompl::control::DirectedControlSampler {
 public:
  /// @brief A sampler choosing through `ranker`.
  HeuristicDirectedControlSampler(const ompl::control::SpaceInformation* si,
                                  CandidateRanker* ranker);

  /// @brief The best of k candidates from `source`; `dest` receives its final valid state.
  unsigned int sampleTo(ompl::control::Control* control, const ompl::base::State* source,
                        ompl::base::State* dest) override;
  /// @brief Same as the three-argument form.
  unsigned int sampleTo(ompl::control::Control* control, const ompl::control::Control* previous,
                        const ompl::base::State* source, ompl::base::State* dest) override;

 private:
  CandidateRanker* ranker_;
};

}  // namespace tracked_planner::planning
