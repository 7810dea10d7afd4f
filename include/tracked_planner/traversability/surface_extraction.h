#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTree.h>
#include <Eigen/Core>

#include "tracked_planner/traversability/occupancy_columns.h"
#include "tracked_planner/traversability/settings.h"

namespace tracked_planner::traversability {

/// @brief Surface points: tops of occupied runs with enough free space above for the body.
///
/// Points are sorted by column and, within a column, bottom to top, so a column's points (all
/// its floors) are a contiguous range; the index of a point is its graph vertex id.
struct Surface {
  /// @brief Contact point: centre of the column, top face of the supporting voxel.
  std::vector<Eigen::Vector3f> points;
  /// @brief Linear column index (OccupancyColumns::index) of each point.
  std::vector<uint32_t> column;
  /// @brief Octree z key of the supporting voxel.
  std::vector<uint16_t> key_z;
  /// @brief Free height above the contact point (m); +infinity when open to the sky.
  std::vector<float> clearance;
  /// @brief numColumns() + 1 offsets: points of column c are [column_begin[c], column_begin[c+1]).
  std::vector<uint32_t> column_begin;

  /// @brief Number of surface points.
  size_t size() const { return points.size(); }
};

/// @brief Extracts the surface (multi-level: a floor under a floor is kept when the gap between
/// them is at least `min_clearance`). Unknown voxels count as free when
/// `settings.unknown_is_free`, otherwise the clearance must be known free in the octree.
/// Throws Error(kInvalidInput) when the map has no surface at all.
Surface extractSurface(const octomap::OcTree& tree, const OccupancyColumns& columns,
                       const TraversabilitySettings& settings);

}  // namespace tracked_planner::traversability
