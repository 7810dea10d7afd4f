#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "tracked_planner/terrain/map_loader.h"

namespace tracked_planner::terrain {

/// @brief Reads a `.pcd` or `.ply` point cloud with PCL and inserts every finite point as an
/// occupied voxel (no ray casting: free space stays unknown).
///
/// Points are scaled, translated and optionally voxel-filtered as `options` says. When the
/// points' median spacing (medianPointSpacing(), after the filter and scale) exceeds the
/// resolution, `options.warn` gets a message saying so. Throws Error(kInvalidInput) for
/// unreadable files and clouds without a finite point.
std::shared_ptr<octomap::OcTree> loadPointCloud(const std::string& path,
                                                const MapLoadOptions& options);

/// @brief The median distance from a point to its nearest other point, in the cloud's units:
/// over the points of eight boxes of side `box` centred on seeded random points, with PCL's
/// kd-tree on the boxes' points only (bounded cost on dense clouds), each query in the inner
/// half of its box, where the nearest point within box / 4 is always found; a query without
/// one counts box / 4. 0 for fewer than two points.
double medianPointSpacing(const pcl::PointCloud<pcl::PointXYZ>& cloud, double box,
                          std::uint64_t seed = 1);

}  // namespace tracked_planner::terrain
