#pragma once

#include <octomap/OcTree.h>
#include <Eigen/Core>

namespace tracked_planner::terrain {

/// @brief How a start is put onto the surface (see docs/architecture.md, "Start placement").
struct PlacementOptions {
  /// Farthest (m, vertically) a surface may lie from the given height.
  double tolerance = 0.3;
  /// Radius (m) of the disc around (x, y) whose columns support the robot.
  double radius = 0.5;
  /// Surface tops within this height (m) of the chosen one belong to the same level.
  double max_step = 0.2;
  /// Free space (m) a column's top needs above it to be a surface.
  double clearance = 0.5;
};

/// @brief A ground-contact point placed on the surface.
struct PlacedPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< @brief x, y as given, z placed.
  double moved = 0.0;  ///< @brief How far z moved (m, signed: placed - given).
};

/// @brief Places a ground-contact point (x, y, z) on the surface nearest to z.
///
/// Surfaces are the tops of occupied runs with `clearance` free (or unknown) above, in the
/// columns within `radius` of (x, y). The level is the surface nearest to z vertically (so
/// under a second floor the floor nearer to z wins, not the highest); the placed z is the
/// highest top of that level within the disc (within `max_step` of it), where a robot
/// resting there touches the terrain. Throws Error(kInvalidStart) with the reason for a
/// non-finite point, one off the map and one with no surface within `tolerance`.
PlacedPoint placeOnSurface(const octomap::OcTree& tree, const Eigen::Vector3d& point,
                           const PlacementOptions& options);

}  // namespace tracked_planner::terrain
