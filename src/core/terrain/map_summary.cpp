#include "tracked_planner/terrain/map_summary.h"

#include <limits>

namespace tracked_planner::terrain {

MapSummary summarizeMap(const octomap::OcTree& tree) {
  MapSummary s;
  s.resolution = tree.getResolution();
  s.nodes = tree.size();
  s.memory_bytes = tree.memoryUsage();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  const unsigned max_depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    ++s.occupied_leaves;
    const unsigned levels = max_depth - it.getDepth();
    s.occupied_voxels += std::size_t{1} << (3 * levels);
    const double half = it.getSize() / 2.0;
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    lo = lo.cwiseMin(c - Eigen::Vector3d::Constant(half));
    hi = hi.cwiseMax(c + Eigen::Vector3d::Constant(half));
  }
  if (s.occupied_leaves > 0) {
    s.min = lo;
    s.max = hi;
  }
  return s;
}

}  // namespace tracked_planner::terrain
