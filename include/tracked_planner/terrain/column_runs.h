#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <octomap/OcTree.h>

namespace tracked_planner::terrain {

/// @brief The occupied cells of an octree as sorted, merged vertical key runs per (x, y) key
/// column on a dense grid over the occupied extent: "what is occupied here and just above or
/// below" in O(runs per column) instead of an octree descent per cell.
class ColumnRuns {
 public:
  /// @brief An inclusive range of z keys.
  using Run = std::pair<int, int>;

  /// @brief The runs of one column, lowest first.
  class Span {
   public:
    Span(const Run* begin, const Run* end) : begin_(begin), end_(end) {}
    const Run* begin() const { return begin_; }
    const Run* end() const { return end_; }
    std::size_t size() const { return static_cast<std::size_t>(end_ - begin_); }
    bool empty() const { return begin_ == end_; }
    const Run& operator[](std::size_t i) const { return begin_[i]; }

   private:
    const Run* begin_;
    const Run* end_;
  };

  /// @brief Collects the occupied leaves of `tree` (pruned ones expanded to cells). Throws
  /// Error(kInvalidInput) when the occupied (x, y) extent needs more than 2^26 columns.
  explicit ColumnRuns(const octomap::OcTree& tree);

  /// @brief Runs given per column on the grid of keys x0 .. x0 + nx - 1, y0 .. y0 + ny - 1:
  /// column (x, y)'s runs are runs[begin[i]] .. runs[begin[i + 1] - 1] with
  /// i = (x - x0) * ny + (y - y0), sorted and disjoint.
  ColumnRuns(int x0, int y0, int nx, int ny, std::vector<std::uint32_t> begin,
             std::vector<Run> runs);

  /// @brief True if the cell with keys (x, y, z) is occupied.
  bool occupied(int x, int y, int z) const;

  /// @brief The runs of column (x, y), lowest first; empty for an empty column or one off the
  /// grid.
  Span runs(int x, int y) const {
    if (!contains(x, y)) return {nullptr, nullptr};
    return runsAt(index(x, y));
  }

  /// @brief The runs of the column with grid index (x - x0()) * sizeY() + (y - y0()), which
  /// must be on the grid (no check).
  Span runsAt(std::size_t index) const {
    return {runs_.data() + begin_[index], runs_.data() + begin_[index + 1]};
  }

  /// @brief Lowest x key of the grid (keys x0 .. x0 + sizeX() - 1).
  int x0() const { return x0_; }
  /// @brief Lowest y key of the grid.
  int y0() const { return y0_; }
  /// @brief Columns along x; 0 for a map without occupied cells.
  int sizeX() const { return nx_; }
  /// @brief Columns along y.
  int sizeY() const { return ny_; }
  /// @brief Occupied cells in all runs.
  std::size_t numCells() const { return cells_; }
  /// @brief True when every leaf of the tree was occupied at the clamping maximum, as the
  /// loaders make them (no free leaves, no other occupancy values).
  bool onlyFullyOccupied() const { return only_fully_occupied_; }
  /// @brief True when OctoMap's updateInnerOccupancy() and prune() would not change the tree:
  /// every inner node holds its children's maximum and none has eight leaf children of one
  /// value (as the loaders and editCells() leave a tree).
  bool pruned() const { return pruned_; }

 private:
  bool contains(int x, int y) const {
    // One unsigned comparison per axis: below x0 wraps to a large value.
    return static_cast<unsigned>(x - x0_) < static_cast<unsigned>(nx_) &&
           static_cast<unsigned>(y - y0_) < static_cast<unsigned>(ny_);
  }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(x - x0_) * static_cast<std::size_t>(ny_) +
           static_cast<std::size_t>(y - y0_);
  }

  int x0_ = 0, y0_ = 0, nx_ = 0, ny_ = 0;
  std::size_t cells_ = 0;
  bool only_fully_occupied_ = true;
  bool pruned_ = true;
  std::vector<std::uint32_t> begin_;  // nx * ny + 1 offsets into runs_
  std::vector<Run> runs_;
};

}  // namespace tracked_planner::terrain
