#pragma once

#include <string>

namespace tracked_planner::terrain {

/// @brief The extension of a path in lower case, with its dot (".pcd"), or "" if none.
std::string lowerExtension(const std::string& path);

}  // namespace tracked_planner::terrain
