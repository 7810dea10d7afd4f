#pragma once

#include <functional>
#include <memory>
#include <vector>

#include <octomap/OcTree.h>
#include <Eigen/Core>

namespace tracked_planner::terrain {

/// @brief Composes builtin worlds from a height field plus free-standing slabs, then voxelises.
///
/// Columns are the map's voxel columns; a column is solid from a band below its top up to the
/// top (centres strictly below the top are occupied). The band reaches down to the lowest
/// neighbouring top minus `thickness`, so vertical faces are closed and nothing is hollow
/// from the side, while large platforms cost only a thin band of voxels.
class HeightMapBuilder {
 public:
  /// @brief A grid covering [x_min, x_max) x [y_min, y_max) with ground top at z = 0.
  ///
  /// The caller keeps the grid inside the octree's addressable cube (octreeHalfExtent) and
  /// its column count reasonable; makeBuiltinWorld() checks both.
  HeightMapBuilder(double resolution, double x_min, double x_max, double y_min, double y_max,
                   double thickness);

  /// @brief Raises every column whose centre satisfies `inside` to at least `top(x, y)`.
  void raise(const std::function<bool(double, double)>& inside,
             const std::function<double(double, double)>& top);

  /// @brief Like raise(), visiting only the columns whose centres lie in [x0, x1] x [y0, y1]:
  /// a feature's cost follows its own area, not the world's.
  void raise(const std::function<bool(double, double)>& inside,
             const std::function<double(double, double)>& top, double x0, double x1, double y0,
             double y1);

  /// @brief Raises the columns of an axis-aligned rectangle to at least a constant height.
  void raiseBox(double x0, double x1, double y0, double y1, double top);
  /// @brief Lowers the top of the columns whose centres lie in [x0, x1) x [y0, y1) to at most
  /// `top` (trenches and gaps; their walls are closed down to the new top minus thickness).
  void lowerBox(double x0, double x1, double y0, double y1, double top);

  /// @brief Adds a solid axis-aligned box independent of the height field (an upper floor).
  void addSlab(const Eigen::Vector3d& min, const Eigen::Vector3d& max);

  /// @brief Top of the height field at (x, y), or of a slab above it, whichever is higher.
  double topAt(double x, double y) const;

  /// @brief Voxelises the height field and slabs into a new tree.
  std::shared_ptr<octomap::OcTree> build() const;

 private:
  double resolution_;
  double thickness_;
  int i0_, j0_, nx_, ny_;
  std::vector<double> top_;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> slabs_;

  double& top(int i, int j) { return top_[static_cast<std::size_t>(j) * nx_ + i]; }
  double top(int i, int j) const { return top_[static_cast<std::size_t>(j) * nx_ + i]; }
  double centre(int index) const { return (index + 0.5) * resolution_; }
};

}  // namespace tracked_planner::terrain
