#include "tracked_planner/terrain/column_runs.h"

#include <algorithm>

namespace tracked_planner::terrain {

ColumnRuns::ColumnRuns(const octomap::OcTree& tree) {
  const unsigned max_depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const octomap::OcTreeKey lo = it.getIndexKey();
    const int cells = 1 << (max_depth - it.getDepth());
    for (int i = 0; i < cells; ++i) {
      for (int j = 0; j < cells; ++j) {
        runs_[pack(lo[0] + i, lo[1] + j)].emplace_back(lo[2], lo[2] + cells - 1);
      }
    }
  }
  for (auto& [column, runs] : runs_) {
    std::sort(runs.begin(), runs.end());
    std::vector<Run> merged;
    for (const Run& r : runs) {
      if (!merged.empty() && r.first <= merged.back().second + 1) {
        merged.back().second = std::max(merged.back().second, r.second);
      } else {
        merged.push_back(r);
      }
    }
    runs.swap(merged);
  }
}

bool ColumnRuns::occupied(int x, int y, int z) const {
  const auto it = runs_.find(pack(x, y));
  if (it == runs_.end()) return false;
  for (const Run& r : it->second) {
    if (z < r.first) return false;
    if (z <= r.second) return true;
  }
  return false;
}

const std::vector<ColumnRuns::Run>& ColumnRuns::runs(int x, int y) const {
  static const std::vector<Run> kEmpty;
  const auto it = runs_.find(pack(x, y));
  return it == runs_.end() ? kEmpty : it->second;
}

}  // namespace tracked_planner::terrain
