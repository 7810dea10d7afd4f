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
/// node's destructor asserts on it); this frees it.
bool removeCell(octomap::OcTree& tree, const octomap::OcTreeKey& key);

/// @brief Removes the cells `remove` (removeCell()) and sets the finest-level cells `add`
/// occupied at the clamping maximum, then updates inner occupancy and prunes, giving the tree
/// OctoMap's updateInnerOccupancy() and prune() would. Keys in any order (each list is
/// walked in the tree's order, keys sharing their descent).
/// @param pruned the tree is one those two calls would not change (every inner node holds its
/// children's maximum, none has eight leaf children of one value; see
/// ColumnRuns::pruned()): only the nodes on the edited paths are updated and pruned.
void editCells(octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& add,
               const std::vector<octomap::OcTreeKey>& remove, bool pruned = false);

}  // namespace tracked_planner::terrain
