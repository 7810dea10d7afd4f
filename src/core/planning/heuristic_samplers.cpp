#include "tracked_planner/planning/heuristic_samplers.h"

namespace tracked_planner::planning {

HeuristicControlSampler::HeuristicControlSampler(const ompl::control::ControlSpace* space,
                                                 CandidateRanker* ranker)
    : ompl::control::ControlSampler(space),
      ranker_(ranker),
      uniform_(space->allocDefaultControlSampler()) {}

void HeuristicControlSampler::sample(ompl::control::Control* control) {
  uniform_->sample(control);
}

void HeuristicControlSampler::sampleNext(ompl::control::Control* control,
                                         const ompl::control::Control* /*previous*/,
                                         const ompl::base::State* state) {
  chosen_steps_ = ranker_->choose(state, control, nullptr);
  // Every candidate failed: a uniform control, which the planner will record as a failure.
  if (chosen_steps_ == 0) uniform_->sample(control);
}

unsigned int HeuristicControlSampler::sampleStepCount(unsigned int min_steps,
                                                      unsigned int max_steps) {
  const unsigned steps = chosen_steps_;
  chosen_steps_ = 0;
  return steps != 0 ? steps : ompl::control::ControlSampler::sampleStepCount(min_steps, max_steps);
}

HeuristicDirectedControlSampler::HeuristicDirectedControlSampler(
    const ompl::control::SpaceInformation* si, CandidateRanker* ranker)
    : ompl::control::DirectedControlSampler(si), ranker_(ranker) {}

unsigned int HeuristicDirectedControlSampler::sampleTo(ompl::control::Control* control,
                                                       const ompl::base::State* source,
                                                       ompl::base::State* dest) {
  return ranker_->choose(source, control, dest);
}

unsigned int HeuristicDirectedControlSampler::sampleTo(ompl::control::Control* control,
                                                       const ompl::control::Control* /*previous*/,
                                                       const ompl::base::State* source,
                                                       ompl::base::State* dest) {
  return sampleTo(control, source, dest);
}

}  // namespace tracked_planner::planning
