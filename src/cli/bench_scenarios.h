#pragma once

#include <string>
#include <vector>

#include "tracked_planner/planning/scenarios.h"

namespace tracked_planner::cli {

/// @brief The real scan's default location: ../shared/data next to the repository.
std::string defaultRealScanPath();

/// @brief Loads a benchmark scenario: one of planning::scenarioNames(), or one of
/// planning::realScanScenarioNames() from the point cloud at `real_scan_path`. Throws
/// Error(kInvalidInput) for an unknown name or a missing scan.
planning::LoadedScenario loadBenchScenario(const std::string& name,
                                           const std::string& real_scan_path);

/// @brief The names `--scenarios all` stands for: the builtin suite, plus the real-scan pairs
/// when the file exists.
std::vector<std::string> allBenchScenarios(const std::string& real_scan_path);

}  // namespace tracked_planner::cli
