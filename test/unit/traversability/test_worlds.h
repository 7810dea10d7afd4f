#pragma once

// Small octree builders for traversability tests (occupied voxels only, free space unknown,
// like the builtin worlds).

#include <cmath>
#include <memory>

#include <octomap/OcTree.h>
#include <Eigen/Core>

namespace tracked_planner::traversability::test {

/// Marks occupied every voxel whose centre lies in [lo, hi] (metres).
inline void fillBox(octomap::OcTree& tree, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const double res = tree.getResolution();
  for (double x = std::floor(lo.x() / res) * res + 0.5 * res; x <= hi.x(); x += res) {
    if (x < lo.x()) continue;
    for (double y = std::floor(lo.y() / res) * res + 0.5 * res; y <= hi.y(); y += res) {
      if (y < lo.y()) continue;
      for (double z = std::floor(lo.z() / res) * res + 0.5 * res; z <= hi.z(); z += res) {
        if (z < lo.z()) continue;
        tree.setNodeValue(x, y, z, tree.getClampingThresMaxLog(), /*lazy_eval=*/true);
      }
    }
  }
}

/// Finishes lazy insertion.
inline void finish(octomap::OcTree& tree) {
  tree.updateInnerOccupancy();
  tree.prune();
}

/// Flat ground slab with its top at z = 0 over [x0, x1] x [y0, y1], 0.2 m thick.
inline void addGround(octomap::OcTree& tree, double x0, double x1, double y0, double y1) {
  fillBox(tree, {x0, y0, -0.2}, {x1, y1, 0.0});
}

}  // namespace tracked_planner::traversability::test
