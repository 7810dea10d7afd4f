#pragma once

#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>
#include <Eigen/Core>

namespace tracked_planner::terrain {

/// @brief A generated test world with its conventional start and goal.
///
/// Convention for every world: the top of the ground is z = 0 around the origin, the robot
/// starts at (0, 0) heading +x, the feature begins at x = 2 m and spans at least y in [-2, 2],
/// and the default goal is at x = 5 m, y = 0 on whatever surface is there. Start and goal z are
/// ground-contact heights.
struct BuiltinWorld {
  std::shared_ptr<octomap::OcTree> tree;
  Eigen::Vector4d start{0.0, 0.0, 0.0, 0.0};  ///< x, y, z, yaw
  Eigen::Vector3d goal{5.0, 0.0, 0.0};        ///< x, y, z
};

/// @brief Most voxel columns a builtin world may have (200 m x 200 m at 0.05 m, 16e6, fits).
constexpr double kMaxBuiltinColumns = 16.2e6;

/// @brief Generates `NAME[:k=v,k=v]` (without the `builtin:` prefix) at the given resolution.
///
/// Names: flat, step (h), stairs (n, rise, run), ramp (angle [deg], length), rubble (seed,
/// density), two_level (height), rescue. Unknown names or parameters, and non-finite or
/// out-of-range values, and a resolution too fine for the extent (the octree's addressable cube
/// or kMaxBuiltinColumns), throw Error(kInvalidInput). The same spec always gives the same tree.
BuiltinWorld makeBuiltinWorld(const std::string& spec, double resolution);

/// @brief Names of all builtin worlds, for help texts and tests.
std::vector<std::string> builtinWorldNames();

}  // namespace tracked_planner::terrain
