#pragma once

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include <octomap/OcTree.h>

namespace tracked_planner::terrain {

/// @brief The occupied cells of an octree as sorted, merged vertical key runs per (x, y) key
/// column: "what is occupied here and just above or below" in O(runs per column) instead of an
/// octree descent per cell.
class ColumnRuns {
 public:
  /// @brief An inclusive range of z keys.
  using Run = std::pair<int, int>;

  /// @brief Collects the occupied leaves of `tree` (pruned ones expanded to cells).
  explicit ColumnRuns(const octomap::OcTree& tree);

  /// @brief True if the cell with keys (x, y, z) is occupied.
  bool occupied(int x, int y, int z) const;

  /// @brief The runs of column (x, y), lowest first; empty for an empty column.
  const std::vector<Run>& runs(int x, int y) const;

  /// @brief Every non-empty column: its (x, y) keys packed by pack(), and its runs.
  const std::unordered_map<std::uint64_t, std::vector<Run>>& columns() const { return runs_; }

  /// @brief The map key of column (x, y).
  static std::uint64_t pack(int x, int y) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32 |
           static_cast<std::uint32_t>(y);
  }
  /// @brief The x key of a packed column.
  static int unpackX(std::uint64_t id) { return static_cast<int>(id >> 32); }
  /// @brief The y key of a packed column.
  static int unpackY(std::uint64_t id) { return static_cast<int>(id & 0xffffffffu); }

 private:
  std::unordered_map<std::uint64_t, std::vector<Run>> runs_;
};

}  // namespace tracked_planner::terrain
