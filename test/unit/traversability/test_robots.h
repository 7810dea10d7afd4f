#pragma once

// The shipped robots' graph limits for traversability tests, which do not link the physics.

#include "tracked_planner/common/robot_limits.h"

namespace tracked_planner::traversability::test {

/// config/robot.yaml's limits with its URDF's geometry (test_physics'
/// RobotLimits.DefaultRobotDerivesItsGeometryFromTheUrdf checks that they are the shipped ones).
inline RobotLimits flipperRobot() {
  RobotLimits l;
  l.max_step = 0.25;
  l.max_gap = 0.55;
  l.max_slope_deg = 40.0;
  l.max_stairs_slope_deg = 40.0;
  l.footprint_length = 1.2011;
  l.footprint_width = 0.62;
  l.min_clearance = 0.3199;
  l.underbody_clearance = 0.104;
  l.underbody_radius = 0.2693;
  l.underbody_length = 0.46;
  l.underbody_width = 0.28;
  return l;
}

/// config/robot_flipperless.yaml's: RobotLimits' defaults.
inline RobotLimits flipperlessRobot() {
  return RobotLimits{};
}

}  // namespace tracked_planner::traversability::test
