#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "tracked_planner/traversability/terrain_graph.h"

namespace tracked_planner::traversability {

/// @brief Label of a vertex from which no source can be reached.
inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

/// @brief Minimum cumulative weight from every vertex to the nearest source (multi-source
/// Dijkstra, Boost.Graph `dijkstra_shortest_paths` on the CSR graph); sources get 0,
/// unreachable vertices kUnreachable. Throws Error(kInvalidInput) for an out-of-range source.
std::vector<double> computeCostToGo(const WeightedGraph& graph,
                                    const std::vector<uint32_t>& sources);

}  // namespace tracked_planner::traversability
