#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTree.h>

namespace tracked_planner::traversability {

/// @brief Vertically consecutive occupied voxels of one column, as z keys (inclusive).
struct OccupiedRun {
  uint16_t lo = 0;  ///< @brief z key of the lowest voxel.
  uint16_t hi = 0;  ///< @brief z key of the highest voxel.
};

/// @brief The octree's occupied voxels as sorted vertical runs on a dense (x, y) column grid.
///
/// Every later stage asks "what is occupied in the columns around this point"; answering that
/// from runs is O(runs) per column instead of one O(depth) octree search per voxel. Pruned
/// octree leaves are expanded to the finest resolution.
class OccupancyColumns {
 public:
  /// @brief Builds the runs; throws Error(kInvalidInput) for an empty map or one whose (x, y)
  /// extent would need more than 2^26 columns.
  static OccupancyColumns fromOctree(const octomap::OcTree& tree);

  /// @brief Voxel edge length (m).
  double resolution() const { return resolution_; }
  /// @brief Number of columns along x.
  int sizeX() const { return nx_; }
  /// @brief Number of columns along y.
  int sizeY() const { return ny_; }
  /// @brief Total number of columns (sizeX * sizeY).
  size_t numColumns() const { return static_cast<size_t>(nx_) * static_cast<size_t>(ny_); }
  /// @brief Number of occupied finest-resolution voxels.
  size_t numOccupiedVoxels() const { return num_voxels_; }

  /// @brief Linear index of column (cx, cy); both must be in range.
  size_t index(int cx, int cy) const {
    return static_cast<size_t>(cx) * static_cast<size_t>(ny_) + static_cast<size_t>(cy);
  }
  /// @brief True when (cx, cy) is a column of the grid.
  bool contains(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < nx_ && cy < ny_; }
  /// @brief Column of a metric (x, y); false when it lies outside the grid.
  bool columnOf(double x, double y, int* cx, int* cy) const;

  /// @brief Metric x of the centre of column cx.
  double x(int cx) const { return x0_ + cx * resolution_; }
  /// @brief Metric y of the centre of column cy.
  double y(int cy) const { return y0_ + cy * resolution_; }
  /// @brief Metric z of the centre of the voxel with z key kz.
  double zCenter(uint16_t kz) const { return z0_ + (static_cast<int>(kz) - kz0_) * resolution_; }
  /// @brief Metric z of the top face of voxel kz.
  double zTop(uint16_t kz) const { return zCenter(kz) + 0.5 * resolution_; }
  /// @brief Metric z of the bottom face of voxel kz.
  double zBottom(uint16_t kz) const { return zCenter(kz) - 0.5 * resolution_; }
  /// @brief Octree key of the voxel at column (cx, cy), height key kz.
  octomap::OcTreeKey key(int cx, int cy, uint16_t kz) const;

  /// @brief First run of a column (runs are sorted bottom to top).
  const OccupiedRun* runsBegin(size_t column) const { return runs_.data() + run_begin_[column]; }
  /// @brief One past the last run of a column.
  const OccupiedRun* runsEnd(size_t column) const { return runs_.data() + run_begin_[column + 1]; }
  /// @brief Number of occupied voxels of a column that overlap the open height interval
  /// (lo, hi), stopping early once `limit` is reached.
  int countInBand(size_t column, double lo, double hi, int limit) const;

  /// @brief Total number of runs.
  size_t numRuns() const { return runs_.size(); }

 private:
  double resolution_ = 0.0;
  int nx_ = 0;
  int ny_ = 0;
  int kx0_ = 0;  // octree key of column 0
  int ky0_ = 0;
  int kz0_ = 0;  // reference key for zCenter
  double x0_ = 0.0;
  double y0_ = 0.0;
  double z0_ = 0.0;
  size_t num_voxels_ = 0;
  std::vector<uint32_t> run_begin_;  // numColumns() + 1 offsets into runs_
  std::vector<OccupiedRun> runs_;
};

}  // namespace tracked_planner::traversability
