#include "tracked_planner/terrain/octree_edit.h"

#include <array>

namespace tracked_planner::terrain {

bool removeCell(octomap::OcTree& tree, const octomap::OcTreeKey& key) {
  const unsigned depth = tree.getTreeDepth();
  octomap::OcTreeNode* node = tree.getRoot();
  if (node == nullptr) return false;
  // path[d] is the node at depth d, pos[d] the index of path[d + 1] among its children.
  std::array<octomap::OcTreeNode*, 17> path{};
  std::array<unsigned, 17> pos{};
  for (unsigned d = 0; d < depth; ++d) {
    path[d] = node;
    pos[d] = octomap::computeChildIdx(key, static_cast<int>(depth - 1 - d));
    if (!tree.nodeChildExists(node, pos[d])) {
      if (tree.nodeHasChildren(node) || d == 0) return false;  // nothing there
      tree.expandNode(node);  // a pruned leaf holding the cell: split it
    }
    node = tree.getNodeChild(node, pos[d]);
  }
  tree.deleteNodeChild(path[depth - 1], pos[depth - 1]);
  // Upwards, a node left without children goes too; it still holds its (empty) child array,
  // which only pruneNode() frees: refill it with equal leaves and prune them away first.
  for (unsigned d = depth - 1; d > 0 && !tree.nodeHasChildren(path[d]); --d) {
    for (unsigned c = 0; c < 8; ++c)
      tree.createNodeChild(path[d], c);
    tree.pruneNode(path[d]);
    tree.deleteNodeChild(path[d - 1], pos[d - 1]);
  }
  if (!tree.nodeHasChildren(tree.getRoot())) tree.clear();
  return true;
}

void editCells(octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& add,
               const std::vector<octomap::OcTreeKey>& remove) {
  for (const auto& k : remove)
    removeCell(tree, k);
  const float max_log = tree.getClampingThresMaxLog();
  for (const auto& k : add)
    tree.setNodeValue(k, max_log, /*lazy_eval=*/true);
  tree.updateInnerOccupancy();
  tree.prune();
}

}  // namespace tracked_planner::terrain
