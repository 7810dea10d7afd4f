#pragma once

#include <functional>
#include <memory>
#include <string>

#include <octomap/OcTree.h>
#include <Eigen/Core>

#include "tracked_planner/terrain/map_conditioning.h"

namespace tracked_planner::terrain {

/// @brief How a map source is turned into an octree.
struct MapLoadOptions {
  /// Voxel edge (m) for point clouds, meshes and builtin worlds; octree files keep their own.
  double resolution = 0.05;
  /// Uniform scale applied to point clouds and meshes before the translation.
  double scale = 1.0;
  /// Translation (m) applied to point clouds and meshes after scaling.
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();
  /// Voxel-grid filter leaf (m) applied to point clouds before insertion; 0 disables it.
  double voxel_filter = 0.0;
  /// Condition sensor maps (every source but builtin worlds, which are clean by construction)
  /// as conditionMap() says, for planning on them; off: the map as recorded.
  bool condition = false;
  /// What conditioning does.
  ConditioningSettings conditioning;
  /// Called with a one-line message when the source looks wrong for these options: a point
  /// cloud whose points lie further apart than the voxels (median nearest-neighbour distance,
  /// point_cloud_loader.h), which leaves holes between them. Unset: no warnings.
  std::function<void(const std::string&)> warn;
};

/// @brief Loads a map from a file (.bt, .ot, .pcd, .ply, .stl), `builtin:NAME[:k=v,...]` or a
/// simulated scan of either, `scan:[k=v,...:]MAP` (scan_source.h), voxelised at the resolution.
///
/// Throws tracked_planner::Error(kInvalidInput) with a one-line message naming the problem
/// (missing file, unknown extension, truncated data, bad resolution, ...).
std::shared_ptr<octomap::OcTree> loadMap(const std::string& source,
                                         const MapLoadOptions& options = {});

}  // namespace tracked_planner::terrain
