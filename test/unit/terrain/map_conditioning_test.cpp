#include <gtest/gtest.h>

#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "tracked_planner/terrain/column_runs.h"
#include "tracked_planner/terrain/map_conditioning.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/octree_edit.h"

namespace tracked_planner::terrain {
namespace {

using Cell = std::tuple<int, int, int>;

octomap::OcTreeKey keyOf(const Cell& c) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(std::get<0>(c)),
                            static_cast<octomap::key_type>(std::get<1>(c)),
                            static_cast<octomap::key_type>(std::get<2>(c)));
}

// The whole tree as OctoMap writes it (structure and every node's value): equal strings are
// equal trees.
std::string bytes(const octomap::OcTree& tree) {
  std::ostringstream os;
  tree.write(os);
  return os.str();
}

std::unique_ptr<octomap::OcTree> treeOf(const std::set<Cell>& cells) {
  auto tree = std::make_unique<octomap::OcTree>(0.05);
  for (const Cell& c : cells)
    tree->setNodeValue(keyOf(c), tree->getClampingThresMaxLog(), true);
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

TEST(OctreeEdit, AddingAndRemovingCellsGivesTheTreeBuiltFromScratch) {
  for (const unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> coord(32760, 32775), coin(0, 3);
    // Solid blocks (pruned into large leaves) and scattered cells.
    std::set<Cell> cells;
    for (int x = 32760; x < 32768; ++x)
      for (int y = 32760; y < 32768; ++y)
        for (int z = 32764; z < 32768; ++z)
          cells.insert({x, y, z});
    for (int i = 0; i < 300; ++i)
      cells.insert({coord(rng), coord(rng), coord(rng)});
    auto tree = treeOf(cells);
    std::vector<octomap::OcTreeKey> add, remove;
    std::set<Cell> expected;
    for (const Cell& c : cells) {
      if (coin(rng) == 0) {
        remove.push_back(keyOf(c));
      } else {
        expected.insert(c);
      }
    }
    for (int i = 0; i < 200; ++i) {
      const Cell c{coord(rng), coord(rng), coord(rng)};
      if (cells.count(c) == 0) add.push_back(keyOf(c)), expected.insert(c);
    }
    editCells(*tree, add, remove);
    EXPECT_EQ(bytes(*tree), bytes(*treeOf(expected)));
    EXPECT_EQ(ColumnRuns(*tree).numCells(), expected.size());
  }
}

TEST(OctreeEdit, RemovingEveryCellEmptiesTheTree) {
  const std::set<Cell> cells{{100, 100, 100}, {100, 101, 100}, {5000, 7, 9}};
  auto tree = treeOf(cells);
  std::vector<octomap::OcTreeKey> remove;
  for (const Cell& c : cells)
    remove.push_back(keyOf(c));
  editCells(*tree, {}, remove);
  EXPECT_EQ(tree->size(), 0u);
  EXPECT_FALSE(removeCell(*tree, keyOf({100, 100, 100})));
}

std::shared_ptr<octomap::OcTree> scan(const std::string& spec) {
  MapLoadOptions options;
  options.resolution = 0.05;
  return loadMap(spec, options);
}

// Conditioning edits a map as the loaders make it in place and rebuilds any other from its
// new cells: both ways give the same tree. A free leaf far off or a lower occupancy value make
// a map "other"; the rebuild drops the one and sets the other to the maximum.
TEST(MapConditioning, EditedInPlaceEqualsRebuilt) {
  for (const char* spec : {"scan:noise=0.02,dz=0.02,seed=11:builtin:flat",
                           "scan:noise=0.01,dropout=0.1,stray=0.01,seed=3:builtin:rubble",
                           "scan:noise=0.01,occlusion=1,stray=0.02,seed=5:builtin:step"}) {
    SCOPED_TRACE(spec);
    const auto raw = scan(spec);
    octomap::OcTree edited(*raw);
    const ConditioningReport report = conditionMap(edited, {});
    EXPECT_GT(report.dropped + report.moved, 0u);
    EXPECT_GT(report.cells_after, report.cells_before);
    EXPECT_EQ(ColumnRuns(edited).numCells(), report.cells_after);

    octomap::OcTree with_free(*raw);
    with_free.updateNode(octomap::point3d(-40.0F, -40.0F, -40.0F), false);
    octomap::OcTree with_low(*raw);
    const auto first = raw->begin_leafs();
    with_low.setNodeValue(first.getKey(), 0.5F * raw->getClampingThresMaxLog());
    for (octomap::OcTree* other : {&with_free, &with_low}) {
      EXPECT_FALSE(ColumnRuns(*other).onlyFullyOccupied());
      conditionMap(*other, {});
      EXPECT_EQ(bytes(*other), bytes(edited));
    }
  }
}

TEST(MapConditioning, UnchangedMapKeepsItsValues) {
  // builtin:flat is solid 0.2 m down with one level: nothing to drop, move or fill.
  octomap::OcTree tree(*loadMap("builtin:flat"));
  tree.updateNode(octomap::point3d(-40.0F, -40.0F, -40.0F), false);
  const std::string before = bytes(tree);
  const ConditioningReport report = conditionMap(tree, {});
  EXPECT_EQ(report.dropped + report.moved, 0u);
  EXPECT_EQ(report.cells_after, report.cells_before);
  EXPECT_EQ(bytes(tree), before);
}

}  // namespace
}  // namespace tracked_planner::terrain
