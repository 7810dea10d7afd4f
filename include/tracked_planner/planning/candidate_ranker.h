#pragma once

#include <atomic>
#include <limits>
#include <memory>
#include <vector>

#include <ompl/control/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include "tracked_planner/planning/candidate_controls.h"
#include "tracked_planner/planning/contact_goal.h"
#include "tracked_planner/planning/motion_predictor.h"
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

/// @brief How CandidateRanker evaluates its candidates (PlannerSettings mirrors these).
struct RankingSettings {
  int k = 16;                      ///< candidates drawn per expansion
  unsigned failure_backoff = 10;   ///< steps a failing candidate is cut back
  bool lazy = true;                ///< simulate in the order of predicted h, stop early
  double lazy_slack = 0.3;         ///< share of the next prediction's progress given up
  int batch = 1;                   ///< lazy candidates per round
  double track_separation = 0.46;  ///< m between the track centres, for the prediction
};

/// @brief The heuristic step of the method: sample k controls with durations, simulate each
/// from the source step by step through the physics propagator (checking validity after every
/// step, as SpaceInformation::propagateWhileValid does, so every candidate is a real simulated
/// motion), rank the outcomes by h at their ground-contact point (see score()), keep the best.
///
/// A candidate that turns invalid is cut back to `failure_backoff` steps before its first
/// invalid state (dropped if that leaves less than the minimum duration): its last valid states
/// are already committed to the failure, and they would otherwise win the ranking, since the
/// motions that get farthest before failing (at a step too high to climb head-on, the robot
/// rears up over the edge and flips) end nearest the goal.
///
/// Lazily (the default), the candidates are simulated in the order of the h their kinematic
/// prediction (MotionPredictor) reaches, `batch` at a time, until the best simulated h is no
/// worse than the next prediction: a prediction is close to a simulated motion on open ground,
/// so an expansion there costs one or two simulations instead of k, while where the physics
/// holds the robot back (a step, a flight of stairs with the wrong flipper posture) the
/// simulated h falls short of the predictions and more candidates are tried, up to all k.
///
/// Controls and durations are drawn on the calling thread, and the lazy order, the rounds and
/// the predictor's fit do not depend on the workers, so the choice depends only on the seed;
/// the simulations of a round may run on several workers. Unknown h ranks after every finite h;
/// when no candidate has a finite h the first valid one is kept (plain random exploration).
/// The winner's motion is handed to the ReplayPropagator, so a planner propagating the chosen
/// control itself does not simulate it again.
class CandidateRanker {
 public:
  /// @brief A ranker drawing `settings.k` candidates per call from `candidates`, simulating
  /// them with `physics` and recording the winner in `replay` (may be null); both must
  /// outlive it.
  CandidateRanker(const ompl::control::SpaceInformation* si, const PhysicsStateSpace* space,
                  const ompl::control::StatePropagator* physics, ReplayPropagator* replay,
                  std::shared_ptr<const traversability::Heuristic> heuristic,
                  CandidateControls candidates, const RankingSettings& settings,
                  std::shared_ptr<WorkerPool> workers, std::shared_ptr<SearchStats> stats);
  ~CandidateRanker();
  CandidateRanker(const CandidateRanker&) = delete;
  CandidateRanker& operator=(const CandidateRanker&) = delete;

  /// @brief Candidates end at their first state in `goal` (borrowed; null, the default: they
  /// run their whole duration): the search tests only a motion's last state for the goal, so
  /// a motion that crossed the region would otherwise not count as reaching it.
  void setGoal(const ContactGoal* goal) { goal_ = goal; }

  /// @brief The best candidate from `source`: its control into `control`, its final kept
  /// state into `dest` if not null. Returns how many propagation steps of it are kept (all
  /// valid), 0 when no candidate kept the minimum duration.
  unsigned choose(const ompl::base::State* source, ompl::control::Control* control,
                  ompl::base::State* dest);

 private:
  /// Simulates candidate i for its duration, or until it is in the goal; its states (the
  /// first invalid one included) go to motions_[i]; returns how many of them it keeps (see the
  /// class comment).
  unsigned simulate(std::size_t i, const ompl::base::State* source);
  /// Simulates and scores candidates order_[begin, end) on the workers.
  void evaluate(std::size_t begin, std::size_t end, const ompl::base::State* source);
  /// Orders the candidates by predicted h into order_ from a source state with chassis pose
  /// `chassis` and ground contact `contact`; predicted_ holds each one's h.
  void predict(const Eigen::Isometry3d& chassis, const Eigen::Vector3d& contact);
  /// Fits the predictor to the candidates order_[begin, end) simulated from that source.
  void learn(std::size_t begin, std::size_t end, const Eigen::Isometry3d& chassis,
             const Eigen::Vector3d& contact);
  /// A candidate's score at its end's ground contact: h, and with a goal at least the metric
  /// gap to the goal's disc (h is constant within a vertex spacing, 0 on every vertex in the
  /// disc, blind to the last centimetres the goal test measures).
  double score(const Eigen::Vector3d& contact) const;
  /// The control values of candidate i.
  double* values(std::size_t i) const;

  const ompl::control::SpaceInformation* si_;
  const PhysicsStateSpace* space_;
  const ompl::control::StatePropagator* physics_;
  ReplayPropagator* replay_;
  const ContactGoal* goal_ = nullptr;
  std::shared_ptr<const traversability::Heuristic> heuristic_;
  std::shared_ptr<WorkerPool> workers_;
  std::shared_ptr<SearchStats> stats_;
  CandidateControls candidates_;
  const RankingSettings settings_;
  MotionPredictor predictor_;
  ompl::RNG rng_;
  std::vector<ompl::control::Control*> controls_;
  std::vector<std::vector<ompl::base::State*>> motions_;  ///< one state per propagation step
  std::vector<unsigned> durations_;
  std::vector<unsigned> kept_steps_;
  std::vector<double> scores_;
  std::vector<double> predicted_;
  std::vector<std::size_t> order_;  ///< candidates in the order they are simulated
};

}  // namespace tracked_planner::planning
