#include "tracked_planner/terrain/octree_edit.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>

namespace tracked_planner::terrain {
struct ChildArrayTag {};
}  // namespace tracked_planner::terrain

// OctoMap frees a node's child array only when it prunes the node (eight equal leaf
// children) or deletes a whole subtree; deleteNodeChild() leaves the array of a child that
// has none. Nodes befriend every OcTreeBaseImpl, so this specialisation for a tag of ours
// frees it: the alternative, refilling the node with eight leaves to prune, was a third of
// conditioning's edit of the real scan.
template <>
class octomap::OcTreeBaseImpl<tracked_planner::terrain::ChildArrayTag,
                              tracked_planner::terrain::ChildArrayTag> {
 public:
  static void freeChildArray(octomap::OcTreeNode* node) {
    delete[] node->children;
    node->children = nullptr;
  }
};

namespace tracked_planner::terrain {
namespace {

// Deletes child `pos` of `parent`, a node without children (its child array, if any, too).
void deleteEmptyChild(octomap::OcTree& tree, octomap::OcTreeNode* parent, unsigned pos) {
  octomap::OcTreeBaseImpl<ChildArrayTag, ChildArrayTag>::freeChildArray(
      tree.getNodeChild(parent, pos));
  tree.deleteNodeChild(parent, pos);
}

}  // namespace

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
  // Upwards, a node left without children goes too.
  for (unsigned d = depth - 1; d > 0 && !tree.nodeHasChildren(path[d]); --d)
    deleteEmptyChild(tree, path[d - 1], pos[d - 1]);
  if (!tree.nodeHasChildren(tree.getRoot())) tree.clear();
  return true;
}

namespace {

using Path = std::array<octomap::OcTreeNode*, 17>;  // path[d]: the node at depth d

// The depth of the deepest node on both keys' paths (the tree's depth for equal keys): keys
// are handled in turn from there, not from the root.
unsigned sharedDepth(const octomap::OcTreeKey& a, const octomap::OcTreeKey& b, unsigned depth) {
  const unsigned diff =
      static_cast<unsigned>((a.k[0] ^ b.k[0]) | (a.k[1] ^ b.k[1]) | (a.k[2] ^ b.k[2]));
  if (diff == 0) return depth;
  const unsigned bit = 31U - static_cast<unsigned>(__builtin_clz(diff));  // highest differing
  return depth - 1 - bit;
}

// Spreads the 16 bits of v to every third bit.
std::uint64_t spread(std::uint64_t v) {
  v = (v | (v << 32)) & 0x001f00000000ffffULL;
  v = (v | (v << 16)) & 0x001f0000ff0000ffULL;
  v = (v | (v << 8)) & 0x100f00f00f00f00fULL;
  v = (v | (v << 4)) & 0x10c30c30c30c30c3ULL;
  v = (v | (v << 2)) & 0x1249249249249249ULL;
  return v;
}

// The keys in the tree's depth-first order (OctoMap's child index: bit 0 x, 1 y, 2 z), so
// the walk enters each node once and the nodes it touches follow one another.
std::vector<octomap::OcTreeKey> inTreeOrder(const std::vector<octomap::OcTreeKey>& keys) {
  std::vector<std::pair<std::uint64_t, octomap::OcTreeKey>> coded(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const auto& k = keys[i];
    coded[i] = {spread(k.k[0]) | (spread(k.k[1]) << 1) | (spread(k.k[2]) << 2), k};
  }
  std::sort(coded.begin(), coded.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<octomap::OcTreeKey> sorted(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i)
    sorted[i] = coded[i].second;
  return sorted;
}

// removeCell() for each key, keeping the path from one key to the next; a node left without
// children is deleted when the walk leaves it.
void removeCells(octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& keys) {
  if (tree.getRoot() == nullptr) return;
  const unsigned depth = tree.getTreeDepth();
  Path path{};
  std::array<unsigned, 17> pos{};
  path[0] = tree.getRoot();
  unsigned valid = 0;  // path[0 .. valid] are the nodes of the last key's path
  auto leave = [&](unsigned keep) {
    for (; valid > keep; --valid) {
      if (!tree.nodeHasChildren(path[valid]))
        deleteEmptyChild(tree, path[valid - 1], pos[valid - 1]);
    }
  };
  const octomap::OcTreeKey* last = nullptr;
  for (const auto& key : keys) {
    if (last != nullptr) leave(std::min(valid, sharedDepth(*last, key, depth)));
    last = &key;
    bool found = true;
    for (unsigned d = valid; d < depth; ++d) {
      octomap::OcTreeNode* node = path[d];
      pos[d] = octomap::computeChildIdx(key, static_cast<int>(depth - 1 - d));
      if (!tree.nodeChildExists(node, pos[d])) {
        if (tree.nodeHasChildren(node) || d == 0) {  // nothing there
          found = false;
          break;
        }
        tree.expandNode(node);  // a pruned leaf holding the cell: split it
      }
      path[d + 1] = tree.getNodeChild(node, pos[d]);
      valid = d + 1;
    }
    if (!found) continue;
    tree.deleteNodeChild(path[depth - 1], pos[depth - 1]);
    valid = depth - 1;
  }
  leave(0);
  if (!tree.nodeHasChildren(tree.getRoot())) tree.clear();
}

// Sets each key occupied at the clamping maximum as OcTree::setNodeValue() does, keeping the
// path from one key to the next. With `settle`, each inner node the walk leaves (and the
// root, at the end) is pruned or given its children's maximum, as updateInnerOccupancy() and
// prune() would: on a tree they would not change, the nodes off the walk stay as they are.
void addCells(octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& keys, bool settle) {
  if (keys.empty()) return;
  const unsigned depth = tree.getTreeDepth();
  const float max_log = tree.getClampingThresMaxLog();
  if (tree.getRoot() == nullptr) tree.setNodeValue(keys.front(), max_log, /*lazy_eval=*/true);
  Path path{};
  path[0] = tree.getRoot();
  unsigned valid = 0;
  auto leave = [&](unsigned keep) {
    if (valid == depth) --valid;  // a leaf: nothing to settle
    for (; valid > keep; --valid) {
      if (settle && !tree.pruneNode(path[valid])) path[valid]->updateOccupancyChildren();
    }
  };
  const octomap::OcTreeKey* last = nullptr;
  for (const auto& key : keys) {
    if (last != nullptr) leave(std::min(valid, sharedDepth(*last, key, depth)));
    last = &key;
    bool created = false;  // path[d] was created for this key
    for (unsigned d = valid; d < depth; ++d) {
      octomap::OcTreeNode* node = path[d];
      const unsigned pos = octomap::computeChildIdx(key, static_cast<int>(depth - 1 - d));
      bool child_created = false;
      if (!tree.nodeChildExists(node, pos)) {
        if (!tree.nodeHasChildren(node) && !created) {
          tree.expandNode(node);  // a pruned leaf
        } else {
          tree.createNodeChild(node, pos);
          child_created = true;
        }
      }
      path[d + 1] = tree.getNodeChild(node, pos);
      created = child_created;
    }
    path[depth]->setLogOdds(max_log);
    valid = depth;
  }
  leave(0);
  if (settle) tree.getRoot()->updateOccupancyChildren();  // prune() leaves the root
}

}  // namespace

void editCells(octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& add,
               const std::vector<octomap::OcTreeKey>& remove, bool pruned) {
  removeCells(tree, inTreeOrder(remove));
  addCells(tree, inTreeOrder(add), pruned);
  if (pruned) return;
  tree.updateInnerOccupancy();
  tree.prune();
}

}  // namespace tracked_planner::terrain
