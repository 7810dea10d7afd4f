#pragma once

#include <memory>

#include <octomap/OcTree.h>

#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/stl_reader.h"

namespace tracked_planner::terrain {

/// @brief Most lattice samples one mesh may cost by default (under a minute of insertion on
/// one core).
constexpr double kMaxMeshSamples = 1e8;

/// @brief Marks occupied every voxel that a triangle of the mesh passes through (a surface
/// shell, after `options.scale` and `options.translate`), at `options.resolution`.
///
/// Throws Error(kInvalidInput) when a vertex lies outside the tree's addressable cube or the
/// mesh needs more than `max_samples` samples; nothing is inserted then.
void voxelizeMesh(const TriangleMesh& mesh, const MapLoadOptions& options, octomap::OcTree& tree,
                  double max_samples = kMaxMeshSamples);

/// @brief Reads an STL file and voxelises it into a new tree (at most `max_samples`).
std::shared_ptr<octomap::OcTree> loadMesh(const std::string& path, const MapLoadOptions& options,
                                          double max_samples = kMaxMeshSamples);

}  // namespace tracked_planner::terrain
