#pragma once

#include <string>

#include "tracked_planner/physics/robot_config.h"

namespace tracked_planner::physics::test {

/// The default robot with four flippers (config/robot.yaml and its URDF).
inline const RobotConfig& flipperRobot() {
  static const RobotConfig robot =
      loadRobotConfig(std::string(TP_SOURCE_DIR) + "/config/robot.yaml");
  return robot;
}

/// The flipper-less robot (config/robot_flipperless.yaml).
inline const RobotConfig& flipperlessRobot() {
  static const RobotConfig robot =
      loadRobotConfig(std::string(TP_SOURCE_DIR) + "/config/robot_flipperless.yaml");
  return robot;
}

}  // namespace tracked_planner::physics::test
