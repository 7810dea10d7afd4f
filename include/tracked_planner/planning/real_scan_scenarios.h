#pragma once

#include <string>
#include <vector>

#include "tracked_planner/planning/scenarios.h"

namespace tracked_planner::planning {

/// @brief The shared real scan's file name (an outdoor lidar scan, 40 x 40 x 20 m, ground near
/// z = 0), looked for in ../shared/data beside the repository; never part of the repository.
inline constexpr const char* kRealScanFile = "tvs_scan_0000_ds0.1.pcd";

/// @brief Names of the start/goal pairs on the real scan, all on its open ground: `real-scan`
/// (2, 0) to (10, -5), `real-scan-far` (2, 0) to (12, -9), `real-scan-back` (13, -11) to
/// (4, -2) and `real-scan-east` (7, -1) to (13, -11).
std::vector<std::string> realScanScenarioNames();

/// @brief Whether `name` is one of realScanScenarioNames().
bool isRealScanScenario(const std::string& name);

/// @brief Loads a real-scan scenario from the cloud at `scan_path` (0.1 m voxels, conditioned as
/// the planner's commands load sensor maps). Throws Error(kInvalidInput) for an unknown name or
/// a missing scan.
LoadedScenario loadRealScanScenario(const std::string& name, const std::string& scan_path);

}  // namespace tracked_planner::planning
