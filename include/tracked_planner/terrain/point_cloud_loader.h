#pragma once

#include <memory>
#include <string>

#include "tracked_planner/terrain/map_loader.h"

namespace tracked_planner::terrain {

/// @brief Reads a `.pcd` or `.ply` point cloud with PCL and inserts every finite point as an
/// occupied voxel (no ray casting: free space stays unknown).
///
/// Points are scaled, translated and optionally voxel-filtered as `options` says. Throws
/// Error(kInvalidInput) for unreadable files and clouds without a finite point.
std::shared_ptr<octomap::OcTree> loadPointCloud(const std::string& path,
                                                const MapLoadOptions& options);

}  // namespace tracked_planner::terrain
