#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace tracked_planner::traversability {

/// @brief Nearest-vertex queries with a distance threshold (nanoflann kd-tree, 3D, float).
///
/// nanoflann rather than pcl::KdTreeFLANN: header-only, no PointCloud copy, no shared_ptr
/// indirection per query, and a custom result set starts the search with the threshold as its
/// radius, so far queries are pruned early. Queries are const and thread-safe.
class VertexLookup {
 public:
  /// @brief Value of nearest() when no point is within the threshold.
  static constexpr uint32_t kNone = 0xFFFFFFFFu;

  /// @brief Indexes `points`; `ids[i]` is returned for points[i] (sizes must match). The points
  /// are stored in Morton (Z-curve) order so a query touches few cache lines.
  VertexLookup(std::vector<Eigen::Vector3f> points, std::vector<uint32_t> ids);
  ~VertexLookup();
  VertexLookup(const VertexLookup&) = delete;
  VertexLookup& operator=(const VertexLookup&) = delete;

  /// @brief Number of indexed points.
  size_t size() const { return points_.size(); }

  /// @brief Slot (index into points() and ids(), Morton order) of the point nearest to p if it is
  /// at most max_distance away (inclusive), else kNone. NaN queries give kNone.
  uint32_t nearestSlot(const Eigen::Vector3d& p, double max_distance) const;

  /// @brief Id of the nearest point within max_distance, else kNone.
  uint32_t nearest(const Eigen::Vector3d& p, double max_distance) const {
    const uint32_t slot = nearestSlot(p, max_distance);
    return slot == kNone ? kNone : ids_[slot];
  }

  /// @brief The indexed points, by slot.
  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  /// @brief The ids, by slot.
  const std::vector<uint32_t>& ids() const { return ids_; }

 private:
  struct Index;
  void sortByMortonCode();
  std::vector<Eigen::Vector3f> points_;
  std::vector<uint32_t> ids_;
  std::unique_ptr<Index> index_;
};

}  // namespace tracked_planner::traversability
