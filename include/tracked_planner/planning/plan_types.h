#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "tracked_planner/common/status.h"
#include "tracked_planner/planning/planner_settings.h"

namespace tracked_planner::planning {

/// @brief What to plan: start (ground contact x, y, z and yaw), goal (ground contact point,
/// optionally a heading) and the settings (radius, planner, k, model, time limit, seed...).
struct PlanRequest {
  Eigen::Vector4d start = Eigen::Vector4d::Zero();
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  /// Heading (rad) the robot must reach within settings.goal_yaw_tolerance_deg; unset: any.
  std::optional<double> goal_yaw;
  PlannerSettings settings;
};

/// @brief One state of a plan and the control applied from it (zero for the last state).
struct PathPoint {
  double t = 0.0;                                          ///< s since the start
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< chassis (base_link) pose
  double left = 0.0;                                       ///< m/s
  double right = 0.0;                                      ///< m/s
  double duration = 0.0;                                   ///< s the control is applied
  /// Flipper servo targets commanded from this state, [fl, fr, rl, rr] (rad; the front pair
  /// and the rear pair share one target unless flippers are controlled independently); the
  /// last state repeats the targets the flippers hold. Empty for a robot without flippers.
  std::vector<double> flipper_targets;
  /// Flipper angles measured at this state, [fl, fr, rl, rr] (rad); empty without flippers.
  std::vector<double> flippers;
};

/// @brief One simulated motion of the search tree, from its parent state to its own state.
struct ExpandedMotion {
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  double h = std::numeric_limits<double>::quiet_NaN();  ///< cost-to-go at `to`
};

/// @brief Progress of a running plan, reported about once a second.
struct PlanProgress {
  double elapsed_s = 0.0;
  std::size_t expansions = 0;
  std::size_t propagations = 0;
  double best_h = std::numeric_limits<double>::infinity();
};

/// @brief Hooks into a running plan.
struct PlanCallbacks {
  /// Set to true (from any thread) to stop planning; the best partial result is returned.
  const std::atomic<bool>* cancel = nullptr;
  /// Called on the planning thread when the search starts (elapsed 0), then about once a
  /// second (between planner iterations).
  std::function<void(const PlanProgress&)> progress;
  /// Fill PlanResult::motions with the search tree (debug data for rviz and plan.png).
  bool record_motions = true;
};

/// @brief Outcome of a plan: the `result.json` contract plus debug data.
struct PlanResult {
  Status status = Status::kError;
  std::string message;
  double planning_time_s = 0.0;
  std::size_t propagations = 0;
  std::size_t expansions = 0;
  std::size_t tree_states = 0;
  double goal_distance_m = std::numeric_limits<double>::infinity();
  std::vector<PathPoint> path;
  std::uint32_t seed = 0;
  bool validated = false;
  double validation_goal_distance_m = std::numeric_limits<double>::infinity();
  /// Chassis poses every propagation step of the validation run (dense path); when the
  /// re-simulation stopped at an unhealthy state it ends there, off that grid.
  std::vector<Eigen::Isometry3d> trajectory;
  /// The start as placed on the surface (x, y, ground-contact z, yaw); unset if it was not.
  std::optional<Eigen::Vector4d> start;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();  ///< the goal snapped to the surface
  std::optional<double> goal_yaw;                  ///< the requested heading, if any
  double h_start = std::numeric_limits<double>::quiet_NaN();
  double simulated_time_s = 0.0;  ///< physics time simulated while planning
  std::vector<ExpandedMotion> motions;
  PlannerSettings settings;  ///< the settings used (defaults filled in)
};

}  // namespace tracked_planner::planning
