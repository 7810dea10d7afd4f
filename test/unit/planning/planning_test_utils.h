#pragma once

#include <string>

#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/planning/planner_settings.h"
#include "tracked_planner/traversability/settings.h"

namespace tracked_planner::test {

/// @brief The robot shipped in config/.
inline physics::RobotConfig shippedRobot() {
  return physics::loadRobotConfig(std::string(TP_SOURCE_DIR) + "/config/robot.yaml");
}

/// @brief The heuristic settings shipped in config/ with the shipped robot's limits.
inline traversability::TraversabilitySettings shippedTraversability() {
  return traversability::withRobotLimits(
      traversability::loadTraversabilitySettings(std::string(TP_SOURCE_DIR) +
                                                 "/config/traversability.yaml"),
      shippedRobot().limits);
}

/// @brief The planner settings shipped in config/.
inline planning::PlannerSettings shippedPlannerSettings() {
  return planning::loadPlannerSettings(std::string(TP_SOURCE_DIR) + "/config/planner.yaml");
}

}  // namespace tracked_planner::test
