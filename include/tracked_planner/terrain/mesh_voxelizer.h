#pragma once

#include <memory>

#include <octomap/OcTree.h>

#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/stl_reader.h"

namespace tracked_planner::terrain {

/// @brief Marks occupied every voxel that a triangle of the mesh passes through (a surface
/// shell, after `options.scale` and `options.translate`), at `options.resolution`.
void voxelizeMesh(const TriangleMesh& mesh, const MapLoadOptions& options, octomap::OcTree& tree);

/// @brief Reads an STL file and voxelises it into a new tree.
std::shared_ptr<octomap::OcTree> loadMesh(const std::string& path, const MapLoadOptions& options);

}  // namespace tracked_planner::terrain
