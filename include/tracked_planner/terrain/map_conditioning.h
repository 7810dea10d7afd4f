#pragma once

#include <cstddef>

#include <octomap/OcTree.h>

namespace tracked_planner::terrain {

/// @brief How a sensor map is made into terrain (see docs/architecture.md, "Map conditioning").
struct ConditioningSettings {
  /// Every surface top is made solid at least this far down (m), as builtin worlds are; 0 off.
  double solid_depth = 0.2;
  /// Drop isolated returns: top cells with at most one occupied horizontal neighbour and
  /// nothing in the nine cells above.
  bool drop_isolated = true;
  /// Move a top by one cell to the median of the tops within one cell of it in its 3 x 3
  /// columns (at least five of them): noise straddling a voxel boundary, not edges.
  bool smooth_tops = true;
};

/// @brief What conditionMap() changed.
struct ConditioningReport {
  std::size_t cells_before = 0;  ///< occupied cells of the map as it came
  std::size_t cells_after = 0;   ///< occupied cells after conditioning
  std::size_t dropped = 0;       ///< isolated top cells removed
  std::size_t moved = 0;         ///< tops moved by one cell to their neighbourhood's median
};

/// @brief Makes a scanned map behave as terrain: drops isolated returns, moves noisy tops,
/// then fills every column below each surface top down to `solid_depth` (joining the run
/// below when it is nearer). Every decision is taken on the map as it came.
/// A builtin world is left unchanged by the fill (its columns are at least 0.2 m solid).
/// Throws Error(kInvalidInput) for a negative or non-finite depth.
ConditioningReport conditionMap(octomap::OcTree& tree, const ConditioningSettings& settings);

}  // namespace tracked_planner::terrain
