#pragma once

#include <octomap/OcTree.h>
#include <Eigen/Core>

#include "tracked_planner/terrain/map_loader.h"

namespace tracked_planner::terrain {

/// @brief Throws Error(kInvalidInput) unless resolution, scale and translation are usable.
void validateTransformOptions(const MapLoadOptions& options);

/// @brief Applies `options.scale` then `options.translate` to a point.
Eigen::Vector3d transformPoint(const Eigen::Vector3d& p, const MapLoadOptions& options);

/// @brief Half the edge of the cube an OcTree of this resolution can address: its 16-bit keys
/// cover [-32768 * resolution, 32768 * resolution) on every axis.
double octreeHalfExtent(double resolution);

/// @brief True when `p` is finite and inside the tree's addressable cube.
bool inOctreeRange(const octomap::OcTree& tree, const Eigen::Vector3d& p);

/// @brief Marks the voxel containing `p` occupied at full confidence. Inner nodes are updated
/// by finishInsertion(). Throws Error(kInvalidInput) for a point outside the addressable cube
/// (OctoMap's own check converts the coordinate to int first, undefined for far points).
void insertOccupied(octomap::OcTree& tree, const Eigen::Vector3d& p);

/// @brief Updates inner-node occupancy and prunes after a batch of insertOccupied() calls.
void finishInsertion(octomap::OcTree& tree);

}  // namespace tracked_planner::terrain
