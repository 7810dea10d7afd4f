#pragma once

#include <nlohmann/json.hpp>

#include "tracked_planner/planning/plan_types.h"

namespace tracked_planner::cli {

/// @brief The `result.json` object of a plan (contract keys plus `goal`, `h_start`, ...).
nlohmann::json toJson(const planning::PlanResult& result);

/// @brief Debug data for plan.png: expanded motions, the validated trajectory, the path.
nlohmann::json plotData(const planning::PlanResult& result);

}  // namespace tracked_planner::cli
