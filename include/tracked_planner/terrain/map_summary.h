#pragma once

#include <cstddef>

#include <octomap/OcTree.h>
#include <Eigen/Core>

namespace tracked_planner::terrain {

/// @brief Facts about a map, as printed by `tracked_planner_cli convert --json`.
struct MapSummary {
  double resolution = 0.0;
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< bounds of the occupied voxels
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  std::size_t occupied_leaves = 0;  ///< occupied leaf nodes (a pruned leaf counts once)
  std::size_t occupied_voxels = 0;  ///< occupied cells at full resolution
  std::size_t nodes = 0;
  std::size_t memory_bytes = 0;
};

/// @brief Summarises a tree: occupied bounds and counts, node count, memory.
MapSummary summarizeMap(const octomap::OcTree& tree);

}  // namespace tracked_planner::terrain
