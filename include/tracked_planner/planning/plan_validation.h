#pragma once

#include <memory>
#include <vector>

#include <octomap/OcTree.h>

#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/physics/vehicle_model.h"
#include "tracked_planner/planning/plan_types.h"

namespace tracked_planner::planning {

/// @brief Outcome of re-simulating a plan's controls.
struct ValidationResult {
  bool reached = false;
  double goal_distance_m = 0.0;
  std::vector<Eigen::Isometry3d> trajectory;  ///< chassis poses every `sample_period`
  Eigen::Vector3d final_contact = Eigen::Vector3d::Zero();
};

/// @brief Re-simulates `path`'s controls from `start` in a fresh world (open loop), as the
/// robot would execute them, and checks the final ground contact point is within `radius` of
/// `goal`.
ValidationResult validatePlan(std::shared_ptr<const octomap::OcTree> map,
                              const physics::RobotConfig& robot, physics::ModelType model,
                              const Eigen::Vector4d& start, const std::vector<PathPoint>& path,
                              const Eigen::Vector3d& goal, double radius, double sample_period);

/// @brief The ground contact point under a chassis pose.
Eigen::Vector3d contactPointOf(const Eigen::Isometry3d& chassis, double ground_offset);

}  // namespace tracked_planner::planning
