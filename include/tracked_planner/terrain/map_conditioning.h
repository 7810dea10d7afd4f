#pragma once

#include <cstddef>

#include <octomap/OcTree.h>

namespace tracked_planner::terrain {

/// @brief How a sensor map is made into terrain (see docs/architecture.md, "Map conditioning").
struct ConditioningSettings {
  /// Every surface top is made solid at least this far down (m), as builtin worlds are; 0 off.
  double solid_depth = 0.2;
  /// Drop isolated returns: top cells with at most one occupied horizontal neighbour and
  /// nothing in the nine cells above, unless tops near their level lie within the hole reach
  /// (`max_hole`) around them: sparse ground, which hole filling joins.
  bool drop_isolated = true;
  /// Move a top by one cell to the median of the tops within one cell of it in its 3 x 3
  /// columns (at least five of them): noise straddling a voxel boundary, not edges.
  bool smooth_tops = true;
  /// Median passes over the tops (smooth_tops): the first on the map as it came, the others
  /// after hole filling. Sigma 20 mm with the plane 2 cm inside a 5 cm voxel leaves clusters
  /// one cell up after one pass (the surface robot turned 0.16 rad for 2.02), none after three.
  int median_passes = 3;
  /// Median passes after the first evaluate only the columns with a change around them since
  /// the last pass (every other column would stay as it is): the same cells for a fraction of
  /// the work. False evaluates every column (a reference for tests).
  bool incremental_median = true;
  /// Fill holes in continuous ground up to this wide (m; whole voxels, so 0.15 is 3 cells at
  /// 0.05 m and 1 at 0.1 m, none from 0.2 m): a column with nothing at the level of the
  /// nearest tops on either side along x, y or a diagonal, those tops within one cell of each
  /// other, gets a top at their interpolated height (lidar shadows, dropout, points sparser
  /// than the voxels). Well below the 0.3 m gaps the robots must see as gaps; 0 off.
  double max_hole = 0.15;
  /// Drop floating returns first: a 26-connected cluster of at most this many occupied cells
  /// whose every run stands at least `floating_gap` above the run below it in its column and
  /// that touches no column's lowest run (dust, spray, stray returns beside vegetation; a
  /// roof, a canopy or an upper floor is larger, a trunk or a wall stands on the ground).
  /// Counted in cells, not volume: a return marks one voxel whatever the voxel size. 0 off.
  int max_floating_cells = 8;
  /// Free height (m) a floating cluster must have under it; less rests on the run below and is
  /// the floor's own noise (at 0.1 m a floor's samples often leave one empty cell in a column).
  double floating_gap = 0.15;
  /// Free height (m) the 3 x 3 columns above a floating cluster must have for it to drop
  /// (keeps a sparsely sampled pole's lower fragments); 0: no condition.
  double floating_free_above = 0.0;
};

/// @brief What conditionMap() changed.
struct ConditioningReport {
  std::size_t cells_before = 0;  ///< occupied cells of the map as it came
  std::size_t cells_after = 0;   ///< occupied cells after conditioning
  std::size_t dropped = 0;       ///< isolated top cells removed
  std::size_t floating = 0;      ///< cells of floating clusters removed
  std::size_t moved = 0;         ///< tops moved by one cell to their neighbourhood's median
  std::size_t filled = 0;        ///< hole columns given a top
};

/// @brief Makes a scanned map behave as terrain: drops floating returns (`max_floating_cells`)
/// and isolated ones, moves noisy tops,
/// fills every column below each surface top down to `solid_depth` (joining the run below
/// when it is nearer), fills holes (`max_hole`) as solid, then moves tops to their median
/// again (`median_passes`). Each stage decides on the previous one's whole result, so nothing
/// depends on the order of the columns.
/// A builtin world is left unchanged (its columns are at least 0.2 m solid, without holes).
/// Throws Error(kInvalidInput) for a negative or non-finite depth, hole size, floating gap or
/// free height, a negative max_floating_cells, or median_passes outside 1 .. 10.
ConditioningReport conditionMap(octomap::OcTree& tree, const ConditioningSettings& settings);

}  // namespace tracked_planner::terrain
