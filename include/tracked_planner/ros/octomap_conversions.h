#pragma once

#include <memory>

#include <octomap/OcTree.h>

#include "tracked_planner/Octomap.h"
#include "tracked_planner/terrain/map_limits.h"

namespace tracked_planner::ros_layer {

/// @brief Fills an Octomap message (wire-compatible with octomap_msgs/Octomap) from a tree.
/// `binary` selects the free/occupied stream (like octomap_msgs::binaryMapToMsg) or the full
/// one (fullMapToMsg). The header is left to the caller.
void treeToMessage(const octomap::OcTree& tree, bool binary, tracked_planner::Octomap& msg);

/// @brief Builds a tree from an Octomap message; throws Error(kInvalidInput) naming what is
/// wrong (unknown id, bad resolution, empty, truncated or oversized data, a tree over
/// `limits`), before allocating the tree.
std::shared_ptr<octomap::OcTree> messageToTree(const tracked_planner::Octomap& msg,
                                               const terrain::MapLimits& limits = {});

}  // namespace tracked_planner::ros_layer
