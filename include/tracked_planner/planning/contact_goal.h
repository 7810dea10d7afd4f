#pragma once

#include <atomic>
#include <memory>
#include <optional>

#include <ompl/base/goals/GoalRegion.h>
#include <Eigen/Geometry>

#include "tracked_planner/planning/physics_state_space.h"
#include "tracked_planner/traversability/heuristic.h"

namespace tracked_planner::planning {

/// @brief Absolute heading error (rad, in [0, pi]) of a chassis pose from `yaw`.
double headingError(const Eigen::Isometry3d& chassis, double yaw);

/// @brief The goal region: the robot's ground contact point within `radius` of the goal and,
/// when a goal yaw is given, its heading within `yaw_tolerance` (rad) of it.
///
/// distanceGoal() is the contact point's distance, plus, while the heading is outside its
/// tolerance, the radius and 0.5 m per radian of excess: below the threshold exactly when both
/// conditions hold, and still ordering approximate solutions sensibly.
///
/// With a heuristic (rankByHeuristic()), isSatisfied()'s distance for a state outside the goal
/// is its cost-to-go h instead (plus the same heading term; kUnreachableDistance where h is
/// unknown or infinite). Planners take that distance as their notion of progress: KPIECE1
/// scores a new cell 1 / distance and keeps its goal-biased samples by it, RRT and SST choose
/// approximate solutions by it. So the tree grows where the terrain graph says the goal is
/// nearest, not where it is nearest as the crow flies (at the foot of a wall or of stairs
/// climbable only in one place).
class ContactGoal : public ompl::base::GoalRegion {
 public:
  /// @brief A goal at `goal` (metres, world) for states of `space`.
  ContactGoal(const ompl::base::SpaceInformationPtr& si, const PhysicsStateSpace* space,
              const Eigen::Vector3d& goal, double radius, std::optional<double> yaw = {},
              double yaw_tolerance = 0.0);

  /// @brief See the class comment.
  double distanceGoal(const ompl::base::State* state) const override;

  /// @brief The same measure for a chassis pose (e.g. the end of a re-simulation).
  double distanceOf(const Eigen::Isometry3d& chassis) const;

  /// @brief Whether the state is in the region, without recording it as reached (for
  /// candidate motions the search may not keep).
  bool contains(const ompl::base::State* state) const;

  /// @brief How far a ground contact point is outside the goal's disc (m; negative inside),
  /// heading aside.
  double gap(const Eigen::Vector3d& contact) const {
    return (contact - goal_).norm() - getThreshold();
  }

  /// @brief Reports h as the distance of states outside the goal (see the class comment).
  void rankByHeuristic(std::shared_ptr<const traversability::Heuristic> heuristic) {
    heuristic_ = std::move(heuristic);
  }
  /// @brief The distance rankByHeuristic() reports where h is unknown or unreachable.
  static constexpr double kUnreachableDistance = 1e6;

  /// @brief GoalRegion's test, remembering whether any state satisfied it (thread-safe).
  bool isSatisfied(const ompl::base::State* state, double* distance) const override;
  /// @brief As above, without the distance.
  bool isSatisfied(const ompl::base::State* state) const override;
  /// @brief Whether isSatisfied() has been true for some state: planners test exactly the
  /// motions they add to their tree, so this is "the tree holds an exact solution" (what
  /// ompl::base::exactSolnPlannerTerminationCondition learns only after solve() returns).
  bool reached() const { return reached_.load(); }

 private:
  /// The heading part of the distance: 0 within the tolerance (or without a goal yaw).
  double headingPenalty(const Eigen::Isometry3d& chassis) const;

  const PhysicsStateSpace* space_;
  Eigen::Vector3d goal_;
  std::optional<double> yaw_;
  double yaw_tolerance_;
  std::shared_ptr<const traversability::Heuristic> heuristic_;
  mutable std::atomic<bool> reached_{false};
};

}  // namespace tracked_planner::planning
