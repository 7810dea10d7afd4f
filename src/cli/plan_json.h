#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "tracked_planner/planning/plan_types.h"

namespace tracked_planner::cli {

/// @brief True when some path point's flipper targets differ within the front or rear pair.
bool independentFlippers(const std::vector<planning::PathPoint>& path);

/// @brief `result.json`'s `path` entries: pose, tracks and duration; with flippers also
/// `front`, `rear` (the pairs' commanded targets, their means under independent control),
/// `flippers` (measured) and, when independentFlippers(path), `flipper_targets` on every entry.
nlohmann::json pathJson(const std::vector<planning::PathPoint>& path);

/// @brief Nose-up pitch (rad) of a chassis pose: the elevation of its forward axis.
double noseUpPitch(const Eigen::Isometry3d& pose);

/// @brief The `result.json` object of a plan (contract keys plus `goal`, `h_start`, ...).
nlohmann::json toJson(const planning::PlanResult& result);

/// @brief Debug data for plan.png: expanded motions, the validated trajectory (positions and
/// nose-up pitch every `trajectory_dt` s), the path, and `states` (the path as in result.json).
nlohmann::json plotData(const planning::PlanResult& result);

}  // namespace tracked_planner::cli
