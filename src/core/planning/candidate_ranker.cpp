#include "tracked_planner/planning/candidate_ranker.h"

#include <cmath>

#include <ompl/control/spaces/RealVectorControlSpace.h>

namespace tracked_planner::planning {

CandidateRanker::CandidateRanker(const ompl::control::SpaceInformation* si,
                                 const PhysicsStateSpace* space,
                                 const ompl::control::StatePropagator* physics,
                                 ReplayPropagator* replay,
                                 std::shared_ptr<const traversability::Heuristic> heuristic,
                                 CandidateControls candidates, int k, unsigned failure_backoff,
                                 std::shared_ptr<WorkerPool> workers,
                                 std::shared_ptr<SearchStats> stats)
    : si_(si),
      space_(space),
      physics_(physics),
      replay_(replay),
      heuristic_(std::move(heuristic)),
      workers_(std::move(workers)),
      stats_(std::move(stats)),
      candidates_(std::move(candidates)),
      failure_backoff_(failure_backoff),
      motions_(static_cast<std::size_t>(k)),
      durations_(static_cast<std::size_t>(k)),
      kept_steps_(static_cast<std::size_t>(k)),
      scores_(static_cast<std::size_t>(k)) {
  for (auto& motion : motions_) {
    controls_.push_back(si_->allocControl());
    motion.resize(si_->getMaxControlDuration());
    si_->allocStates(motion);
  }
}

CandidateRanker::~CandidateRanker() {
  if (replay_ != nullptr) replay_->forget();  // it borrows our states
  for (auto* c : controls_)
    si_->freeControl(c);
  for (auto& motion : motions_)
    si_->freeStates(motion);
}

unsigned CandidateRanker::simulate(std::size_t i, const ompl::base::State* source) {
  const double dt = si_->getPropagationStepSize();
  std::vector<ompl::base::State*>& motion = motions_[i];
  const ompl::base::State* from = source;
  for (unsigned valid = 0; valid < durations_[i]; ++valid) {
    physics_->propagate(from, controls_[i], dt, motion[valid]);
    if (!si_->isValid(motion[valid])) {
      return valid >= failure_backoff_ + si_->getMinControlDuration() ? valid - failure_backoff_
                                                                      : 0;
    }
    from = motion[valid];
  }
  return durations_[i];
}

unsigned CandidateRanker::choose(const ompl::base::State* source, ompl::control::Control* control,
                                 ompl::base::State* dest) {
  if (replay_ != nullptr) replay_->forget();  // its states are about to be overwritten
  const std::size_t k = controls_.size();
  const unsigned min_steps = si_->getMinControlDuration();
  const unsigned max_steps = si_->getMaxControlDuration();
  for (std::size_t i = 0; i < k; ++i) {
    candidates_.draw(PhysicsStateSpace::snapshot(source),
                     controls_[i]->as<ompl::control::RealVectorControlSpace::ControlType>()->values,
                     rng_);
    durations_[i] = static_cast<unsigned>(
        rng_.uniformInt(static_cast<int>(min_steps), static_cast<int>(max_steps)));
  }
  workers_->parallelFor(k, [&](std::size_t i) {
    kept_steps_[i] = simulate(i, source);
    scores_[i] = kept_steps_[i] >= min_steps
                     ? heuristic_->h(space_->contactPoint(motions_[i][kept_steps_[i] - 1]))
                     : std::numeric_limits<double>::quiet_NaN();
  });
  ++stats_->expansions;

  // Lowest finite h wins; then any candidate that lasted long enough; ties keep the first.
  std::size_t best = k;
  for (std::size_t i = 0; i < k; ++i) {
    if (kept_steps_[i] < min_steps) continue;
    if (best == k) {
      best = i;
      continue;
    }
    const double s = scores_[i];
    const double b = scores_[best];
    if (std::isfinite(s) && (!std::isfinite(b) || s < b)) best = i;
  }
  if (best == k) return 0;
  const unsigned steps = kept_steps_[best];
  si_->copyControl(control, controls_[best]);
  if (dest != nullptr) si_->copyState(dest, motions_[best][steps - 1]);
  if (replay_ != nullptr) replay_->record(source, control, motions_[best], steps);
  const double h = scores_[best];
  double seen = stats_->best_h.load();
  while (std::isfinite(h) && h < seen && !stats_->best_h.compare_exchange_weak(seen, h)) {
  }
  return steps;
}

}  // namespace tracked_planner::planning
