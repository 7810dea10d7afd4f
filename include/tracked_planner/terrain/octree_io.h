#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "tracked_planner/terrain/map_limits.h"

namespace tracked_planner::terrain {

/// @brief Reads a `.bt` (binary) or `.ot` (full) OctoMap file; throws Error(kInvalidInput) on a
/// missing, truncated or malformed file, or an octree class other than OcTree, and on a file
/// over `limits` (the header's claimed size and the node stream are checked before allocating).
std::shared_ptr<octomap::OcTree> readOctreeFile(const std::string& path,
                                                const MapLimits& limits = {});

/// @brief Builds an OcTree from the fields of an octomap_msgs/Octomap message.
///
/// `binary` selects OctoMap's binary (free/occupied) or full stream format; `data` is the raw
/// node stream without a file header. Validates id, resolution and that the stream is
/// consumed exactly, and `limits` before anything is allocated (checkOctreeStream); throws
/// Error(kInvalidInput) with a message naming the problem.
std::shared_ptr<octomap::OcTree> octreeFromMessageData(bool binary, const std::string& id,
                                                       double resolution,
                                                       const std::vector<int8_t>& data,
                                                       const MapLimits& limits = {});

/// @brief Serialises an OcTree to the node stream of an octomap_msgs/Octomap message.
std::vector<int8_t> octreeToMessageData(const octomap::OcTree& tree, bool binary);

/// @brief Writes a tree to `.bt` (binary) or `.ot` (full) by the path's extension; throws
/// Error(kInvalidInput) for any other extension or an unwritable path.
void writeOctreeFile(const octomap::OcTree& tree, const std::string& path);

}  // namespace tracked_planner::terrain
