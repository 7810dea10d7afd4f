#pragma once

#include <cmath>
#include <memory>
#include <string>

#include <octomap/OcTree.h>
#include <Eigen/Geometry>

#include "tracked_planner/physics/simulation.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::physics::test {

/// Builtin world at 5 cm, shared read-only.
inline std::shared_ptr<const octomap::OcTree> world(const std::string& spec,
                                                    double resolution = 0.05) {
  return terrain::makeBuiltinWorld(spec, resolution).tree;
}

/// Yaw of a pose (rad).
inline double yawOf(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = pose.linear();
  return std::atan2(r(1, 0), r(0, 0));
}

/// Wraps an angle into (-pi, pi].
inline double wrapAngle(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

}  // namespace tracked_planner::physics::test
