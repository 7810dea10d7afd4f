#pragma once

#include <vector>

#include <octomap/OcTree.h>

namespace tracked_planner::terrain {

/// @brief Removes the finest-level cell `key` from `tree` (expanding a pruned leaf that holds
/// it), and every inner node left without children, so the tree holds exactly what it held
/// but that cell. False when the tree has no node there. Inner occupancy is not updated: call
/// updateInnerOccupancy() and prune() after a batch.
///
/// OctoMap's deleteNode() deletes a node left childless without freeing its child array (the
/// node's destructor asserts on it); this removes such nodes through pruneNode(), which frees it.
bool removeCell(octomap::OcTree& tree, const octomap::OcTreeKey& key);

/// @brief Sets the finest-level cells `add` occupied at the clamping maximum and removes the
/// cells `remove` (removeCell()), then updates inner occupancy and prunes.
void editCells(octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& add,
               const std::vector<octomap::OcTreeKey>& remove);

}  // namespace tracked_planner::terrain
