#pragma once

#include <memory>
#include <mutex>

#include <octomap/OcTree.h>

#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/planning/plan_types.h"
#include "tracked_planner/traversability/heuristic.h"
#include "tracked_planner/traversability/settings.h"

namespace tracked_planner::planning {

/// @brief The facade: plan(request) -> result over one map.
///
/// Owns the map, the robot description and the per-map traversability graph (built on the
/// first plan and reused for every later goal). Failures never throw out of plan(): they
/// come back as a typed PlanResult::status with a message.
class TrackedPlanner {
 public:
  /// @brief A planner for `map` with the given robot and heuristic settings; the graph's robot
  /// limits are the robot's (`robot.limits` replaces those in `traversability`).
  TrackedPlanner(std::shared_ptr<const octomap::OcTree> map, physics::RobotConfig robot,
                 traversability::TraversabilitySettings traversability = {});

  /// @brief Plans from request.start to request.goal (see PlanRequest, PlanResult).
  PlanResult plan(const PlanRequest& request, const PlanCallbacks& callbacks = {});

  /// @brief The per-map traversability graph, built on first use (thread-safe).
  std::shared_ptr<const traversability::TraversabilityGraph> graph();

  /// @brief The map.
  const std::shared_ptr<const octomap::OcTree>& map() const { return map_; }
  /// @brief The robot description.
  const physics::RobotConfig& robot() const { return robot_; }

 private:
  PlanResult planOrThrow(const PlanRequest& request, const PlanCallbacks& callbacks);
  // The start on the surface nearest its z (terrain::placeOnSurface); throws kInvalidStart.
  Eigen::Vector4d placedStart(const Eigen::Vector4d& start) const;

  std::shared_ptr<const octomap::OcTree> map_;
  physics::RobotConfig robot_;
  traversability::TraversabilitySettings traversability_;
  std::mutex graph_mutex_;
  std::shared_ptr<const traversability::TraversabilityGraph> graph_;
};

}  // namespace tracked_planner::planning
