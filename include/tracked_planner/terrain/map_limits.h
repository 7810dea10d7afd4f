#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <octomap/OcTree.h>

namespace tracked_planner::terrain {

/// @brief The largest map the planner accepts; checked before a map is allocated where the
/// source allows it (octomap messages, octree files), else right after loading.
///
/// The octree costs about 40 bytes per node; the traversability graph allocates a dense grid
/// over the occupied x/y bounding box (in voxels), so a map of two voxels 10 km apart is as
/// dangerous as a huge one. config/default.yaml mirrors these for the node.
struct MapLimits {
  std::size_t max_bytes = std::size_t{256} << 20;  ///< serialised octree (message data)
  std::size_t max_nodes = 20000000;                ///< octree nodes (inner and leaves)
  std::size_t max_columns = std::size_t{1} << 26;  ///< x/y cells of the occupied bounding box
};

/// @brief What a serialised octree node stream describes, found without allocating a node.
struct OctreeStreamSummary {
  std::size_t bytes = 0;            ///< bytes the stream occupies
  std::size_t nodes = 0;            ///< nodes it creates (OcTree::size() after reading)
  std::size_t occupied_leaves = 0;  ///< leaves at or above the default occupancy threshold
  std::size_t columns = 0;          ///< x/y cells (finest voxels) of the occupied bounding box
  int max_depth = 0;                ///< deepest node (16 is the finest level)
};

/// @brief Walks a node stream of OctoMap's binary (`binary`) or full format as OcTree's
/// readers would, counting instead of allocating. Stops as soon as `limits.max_nodes` is
/// exceeded. Throws Error(kInvalidInput) naming `where` when the stream is truncated, nests
/// deeper than the tree's 16 levels (OctoMap's recursive reader would overflow the stack) or
/// exceeds a limit (`resolution` only names the cell size in messages).
OctreeStreamSummary checkOctreeStream(const char* data, std::size_t size, bool binary,
                                      double resolution, const MapLimits& limits,
                                      const std::string& where);

/// @brief Throws Error(kInvalidInput) naming `where` when a loaded tree exceeds `limits`.
void checkMapLimits(const octomap::OcTree& tree, const MapLimits& limits, const std::string& where);

/// @brief Throws Error(kInvalidInput) when `limits` has a zero field.
void validate(const MapLimits& limits);

}  // namespace tracked_planner::terrain
