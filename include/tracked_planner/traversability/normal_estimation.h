#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "tracked_planner/traversability/occupancy_columns.h"
#include "tracked_planner/traversability/settings.h"
#include "tracked_planner/traversability/surface_extraction.h"

namespace tracked_planner::traversability {

/// @brief Per-point local plane of the surface.
struct SurfaceNormals {
  /// @brief Unit normal pointing up (nz >= 0); zero when the neighbourhood is too small.
  std::vector<Eigen::Vector3f> normals;
  /// @brief Standard deviation of the neighbours' distances to the plane (m); +inf when unknown.
  std::vector<float> roughness;
  /// @brief Neighbours used (including the point itself).
  std::vector<uint16_t> neighbours;
};

/// @brief PCA normals over the surface points within `settings.normal_radius` (3D).
///
/// The plane is fitted by PCL (pcl::computeMeanAndCovarianceMatrix + pcl::eigen33, what
/// pcl::NormalEstimation does per point); the neighbourhood comes from the column grid, which
/// is exact for points on a voxel lattice and several times faster than a kd-tree radius search.
SurfaceNormals estimateNormals(const Surface& surface, const OccupancyColumns& columns,
                               const TraversabilitySettings& settings);

}  // namespace tracked_planner::traversability
