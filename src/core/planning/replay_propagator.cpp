#include "tracked_planner/planning/replay_propagator.h"

#include <cstring>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

namespace tracked_planner::planning {
namespace {

const double* valuesOf(const ompl::base::State* s) {
  return s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
}

const double* valuesOf(const ompl::control::Control* c) {
  return c->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
}

}  // namespace

ReplayPropagator::ReplayPropagator(ompl::control::SpaceInformation* si,
                                   std::shared_ptr<const ompl::control::StatePropagator> physics)
    : ompl::control::StatePropagator(si), physics_(std::move(physics)) {}

void ReplayPropagator::record(const ompl::base::State* source,
                              const ompl::control::Control* control,
                              const std::vector<ompl::base::State*>& steps, std::size_t count) {
  // The source is copied: a planner may free tree states (SST prunes) before it propagates.
  const double* v = valuesOf(source);
  source_.assign(v, v + si_->getStateDimension());
  const double* u = valuesOf(control);
  control_.assign(u, u + si_->getControlSpace()->getDimension());
  steps_.assign(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(count));
  cursor_ = 0;
}

void ReplayPropagator::forget() {
  source_.clear();
  steps_.clear();
  cursor_ = 0;
}

bool ReplayPropagator::bitwiseEqual(const ompl::base::State* a, const double* b) const {
  return std::memcmp(valuesOf(a), b, si_->getStateDimension() * sizeof(double)) == 0;
}

void ReplayPropagator::propagate(const ompl::base::State* state,
                                 const ompl::control::Control* control, double duration,
                                 ompl::base::State* result) const {
  if (cursor_ < steps_.size() && duration == si_->getPropagationStepSize()) {
    const double* expected = cursor_ == 0 ? source_.data() : valuesOf(steps_[cursor_ - 1]);
    if (bitwiseEqual(state, expected) &&
        std::memcmp(valuesOf(control), control_.data(), control_.size() * sizeof(double)) == 0) {
      si_->copyState(result, steps_[cursor_++]);
      ++replayed_;
      return;
    }
  }
  cursor_ = steps_.size();  // off the recorded motion: it cannot match again
  physics_->propagate(state, control, duration, result);
}

}  // namespace tracked_planner::planning
