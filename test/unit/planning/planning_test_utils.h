#pragma once

#include <cstdint>
#include <string>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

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

/// @brief Seeds every RNG OMPL creates from here on, as a plan does: a test that samples
/// through OMPL (rankers, state samplers, planners) gets the same draws on every run.
inline void seedOmpl(std::uint32_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // "seeds were drawn before": reseeded all the same
  ompl::RNG::setSeed(seed);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

}  // namespace tracked_planner::test
