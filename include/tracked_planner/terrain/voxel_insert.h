#pragma once

#include <octomap/OcTree.h>
#include <Eigen/Core>

#include "tracked_planner/terrain/map_loader.h"

namespace tracked_planner::terrain {

/// @brief Throws Error(kInvalidInput) unless resolution, scale and translation are usable.
void validateTransformOptions(const MapLoadOptions& options);

/// @brief Applies `options.scale` then `options.translate` to a point.
Eigen::Vector3d transformPoint(const Eigen::Vector3d& p, const MapLoadOptions& options);

/// @brief Marks the voxel containing `p` occupied at full confidence; points outside the
/// octree's addressable range are ignored. Inner nodes are updated by finishInsertion().
void insertOccupied(octomap::OcTree& tree, const Eigen::Vector3d& p);

/// @brief Updates inner-node occupancy and prunes after a batch of insertOccupied() calls.
void finishInsertion(octomap::OcTree& tree);

}  // namespace tracked_planner::terrain
