#pragma once

#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>
#include <Eigen/Core>

namespace tracked_planner::planning {

/// @brief A planning problem of the scenario suite shared by tests and benchmarks.
struct Scenario {
  std::string name;  ///< one of scenarioNames()
  std::string map;   ///< map source: `builtin:...`, or `scan:...:builtin:...` for scanned ones
  double resolution = 0.05;
  Eigen::Vector4d start = Eigen::Vector4d::Zero();  ///< x, y, ground z, yaw
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();   ///< ground contact point
  double goal_radius = 0.5;
};

/// @brief A scenario with its map generated.
struct LoadedScenario {
  Scenario scenario;
  std::shared_ptr<octomap::OcTree> map;
};

/// @brief Names of the suite, in order: flat-far, step, stairs, ramp-to-platform, rubble,
/// two-level, stairs-up and stairs-down (0.17 / 0.28 m), step-25cm, gap-30cm, rescue, then the
/// scanned twins (`NAME-scanned`: a seeded simulated lidar scan, conditioned) of flat-far,
/// stairs-up, stairs-down, step-25cm, gap-30cm and rescue.
std::vector<std::string> scenarioNames();

/// @brief Generates the map of a scenario by name (start and goal z from the clean world's
/// surface);
/// throws Error(kInvalidInput) for an unknown name.
LoadedScenario loadScenario(const std::string& name);

}  // namespace tracked_planner::planning
