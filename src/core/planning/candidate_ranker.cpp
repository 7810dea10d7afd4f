#include "tracked_planner/planning/candidate_ranker.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <ompl/control/spaces/RealVectorControlSpace.h>

namespace tracked_planner::planning {

CandidateRanker::CandidateRanker(const ompl::control::SpaceInformation* si,
                                 const PhysicsStateSpace* space,
                                 const ompl::control::StatePropagator* physics,
                                 ReplayPropagator* replay,
                                 std::shared_ptr<const traversability::Heuristic> heuristic,
                                 CandidateControls candidates, const RankingSettings& settings,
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
      settings_(settings),
      predictor_(settings.track_separation),
      motions_(static_cast<std::size_t>(settings.k)),
      durations_(static_cast<std::size_t>(settings.k)),
      kept_steps_(static_cast<std::size_t>(settings.k)),
      scores_(static_cast<std::size_t>(settings.k)),
      predicted_(static_cast<std::size_t>(settings.k)),
      order_(static_cast<std::size_t>(settings.k)) {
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
      const unsigned backoff = settings_.failure_backoff;
      return valid >= backoff + si_->getMinControlDuration() ? valid - backoff : 0;
    }
    from = motion[valid];
    if (goal_ != nullptr && valid + 1 >= si_->getMinControlDuration() && goal_->contains(from)) {
      return valid + 1;
    }
  }
  return durations_[i];
}

void CandidateRanker::evaluate(std::size_t begin, std::size_t end,
                               const ompl::base::State* source) {
  const unsigned min_steps = si_->getMinControlDuration();
  workers_->parallelFor(end - begin, [&](std::size_t j) {
    const std::size_t i = order_[begin + j];
    kept_steps_[i] = simulate(i, source);
    scores_[i] = kept_steps_[i] >= min_steps
                     ? score(space_->contactPoint(motions_[i][kept_steps_[i] - 1]))
                     : std::numeric_limits<double>::quiet_NaN();
  });
}

double CandidateRanker::score(const Eigen::Vector3d& contact) const {
  const double h = heuristic_->h(contact);
  if (goal_ == nullptr || !std::isfinite(h)) return h;
  return std::max(h, goal_->gap(contact));
}

double* CandidateRanker::values(std::size_t i) const {
  return controls_[i]->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
}

void CandidateRanker::predict(const Eigen::Isometry3d& chassis, const Eigen::Vector3d& contact) {
  const double dt = si_->getPropagationStepSize();
  for (std::size_t i = 0; i < controls_.size(); ++i) {
    const double* u = values(i);
    const double h = score(predictor_.predict(chassis, contact, u[0], u[1], durations_[i] * dt));
    predicted_[i] = std::isfinite(h) ? h : std::numeric_limits<double>::infinity();
  }
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::size_t a, std::size_t b) { return predicted_[a] < predicted_[b]; });
}

void CandidateRanker::learn(std::size_t begin, std::size_t end, const Eigen::Isometry3d& chassis,
                            const Eigen::Vector3d& contact) {
  const double dt = si_->getPropagationStepSize();
  for (std::size_t j = begin; j < end; ++j) {
    const std::size_t i = order_[j];
    if (kept_steps_[i] < si_->getMinControlDuration()) continue;
    const ompl::base::State* last = motions_[i][kept_steps_[i] - 1];
    const double* u = values(i);
    predictor_.observe(chassis, contact, space_->chassisPose(last), space_->contactPoint(last),
                       u[0], u[1], kept_steps_[i] * dt);
  }
}

unsigned CandidateRanker::choose(const ompl::base::State* source, ompl::control::Control* control,
                                 ompl::base::State* dest) {
  if (replay_ != nullptr) replay_->forget();  // its states are about to be overwritten
  const std::size_t k = controls_.size();
  const unsigned min_steps = si_->getMinControlDuration();
  const unsigned max_steps = si_->getMaxControlDuration();
  for (std::size_t i = 0; i < k; ++i) {
    candidates_.draw(PhysicsStateSpace::snapshot(source), values(i), rng_);
    durations_[i] = static_cast<unsigned>(
        rng_.uniformInt(static_cast<int>(min_steps), static_cast<int>(max_steps)));
  }
  ++stats_->expansions;

  // Lowest finite h wins; then any candidate that lasted long enough; ties keep the first
  // simulated.
  std::size_t best = k;
  const auto consider = [&](std::size_t i) {
    if (kept_steps_[i] < min_steps) return;
    if (best == k) {
      best = i;
      return;
    }
    const double s = scores_[i];
    const double b = scores_[best];
    if (std::isfinite(s) && (!std::isfinite(b) || s < b)) best = i;
  };
  // Lazily in rounds of `batch` in the order of predicted h, else all k in one round.
  const bool lazy = settings_.lazy;
  const Eigen::Isometry3d chassis = space_->chassisPose(source);
  const Eigen::Vector3d contact = space_->contactPoint(source);
  if (lazy) {
    predict(chassis, contact);
  } else {
    std::iota(order_.begin(), order_.end(), std::size_t{0});
  }
  const double h_source = lazy ? score(contact) : 0.0;
  const std::size_t batch = lazy ? std::min(k, static_cast<std::size_t>(settings_.batch)) : k;
  for (std::size_t next = 0; next < k;) {
    const std::size_t end = std::min(k, next + batch);
    evaluate(next, end, source);
    if (lazy) learn(next, end, chassis, contact);
    for (std::size_t j = next; j < end; ++j)
      consider(order_[j]);
    next = end;
    if (next == k || best == k || !std::isfinite(scores_[best])) continue;
    // An unknown prediction bounds nothing: a finite h already beats an unknown one.
    const double bound = predicted_[order_[next]];
    const double progress = std::isfinite(h_source) ? std::max(0.0, h_source - bound) : 0.0;
    if (!std::isfinite(bound) || scores_[best] <= bound + settings_.lazy_slack * progress) break;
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
