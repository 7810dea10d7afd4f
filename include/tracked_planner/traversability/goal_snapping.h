#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "tracked_planner/traversability/occupancy_columns.h"
#include "tracked_planner/traversability/settings.h"
#include "tracked_planner/traversability/surface_extraction.h"
#include "tracked_planner/traversability/terrain_classification.h"
#include "tracked_planner/traversability/terrain_graph.h"
#include "tracked_planner/traversability/vertex_lookup.h"

namespace tracked_planner::traversability {

/// @brief A goal moved onto the traversable surface.
struct SnappedGoal {
  uint32_t vertex = 0;                                 ///< @brief Graph vertex of the goal.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< @brief Its contact point.
  double distance = 0.0;                               ///< @brief How far the goal was moved (m).
};

/// @brief Snaps a goal (ground-contact point) to the nearest traversable vertex within
/// `settings.goal_snap_tolerance`.
///
/// Throws Error(kInvalidGoal) for a non-finite goal, one off the map, one inside an obstacle
/// (deeper than the tolerance below an occupied top), or one with no surface within the
/// tolerance (in the air); Error(kUnreachableGoal) when there is surface but none of it is
/// traversable, or the snapped vertex has no edge.
SnappedGoal snapGoal(const Eigen::Vector3d& goal, const OccupancyColumns& columns,
                     const Surface& surface, const TerrainAttributes& attributes,
                     const WeightedGraph& graph, const VertexLookup& traversable_lookup,
                     const TraversabilitySettings& settings);

}  // namespace tracked_planner::traversability
