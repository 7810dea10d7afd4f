#pragma once

#include <string>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace tracked_planner::terrain {

/// @brief The map-source prefix of a simulated scan: `scan:[k=v,...:]MAP`.
constexpr const char* kScanPrefix = "scan:";

/// @brief True if `source` names a simulated scan.
bool isScanSource(const std::string& source);

/// @brief The point cloud of `scan:[k=v,...:]MAP`: MAP (a builtin world or a map file, loaded
/// at the scan's spacing) sampled by simulateScan() with the settings `k=v,...`
/// (parseScanSettings()). Throws Error(kInvalidInput) for bad settings or maps.
pcl::PointCloud<pcl::PointXYZ> loadScanCloud(const std::string& source);

}  // namespace tracked_planner::terrain
