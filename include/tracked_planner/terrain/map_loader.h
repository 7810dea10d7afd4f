#pragma once

#include <memory>
#include <string>

#include <octomap/OcTree.h>
#include <Eigen/Core>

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
};

/// @brief Loads a map from a file (.bt, .ot, .pcd, .ply, .stl) or `builtin:NAME[:k=v,...]`.
///
/// Throws tracked_planner::Error(kInvalidInput) with a one-line message naming the problem
/// (missing file, unknown extension, truncated data, bad resolution, ...).
std::shared_ptr<octomap::OcTree> loadMap(const std::string& source,
                                         const MapLoadOptions& options = {});

}  // namespace tracked_planner::terrain
