#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "tracked_planner/common/status.h"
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
    EXPECT_TRUE(ColumnRuns(*tree).pruned());
    octomap::OcTree local(*tree);  // edited paths only: the tree is pruned
    editCells(*tree, add, remove);
    editCells(local, add, remove, /*pruned=*/true);
    const std::string scratch = bytes(*treeOf(expected));
    EXPECT_EQ(bytes(*tree), scratch);
    EXPECT_EQ(bytes(local), scratch);
    EXPECT_EQ(ColumnRuns(*tree).numCells(), expected.size());
    EXPECT_TRUE(ColumnRuns(local).pruned());
  }
}

// pruned() is what lets editCells() settle only the edited paths: false for a tree OctoMap's
// prune() or updateInnerOccupancy() would change.
TEST(ColumnRuns, PrunedSaysWhetherOctoMapWouldChangeTheTree) {
  std::set<Cell> cells;  // a slab two cells thick: leaves of 2 x 2 x 2 cells, and one cell
  for (int x = 32760; x < 32768; ++x)
    for (int y = 32760; y < 32768; ++y)
      for (int z = 32760; z < 32762; ++z)
        cells.insert({x, y, z});
  cells.insert({32770, 32770, 32770});
  const auto tree = treeOf(cells);
  EXPECT_TRUE(ColumnRuns(*tree).pruned());

  // A slab leaf split into eight equal ones (the first leaf down child 0): prune() would
  // merge them.
  octomap::OcTree expanded(*tree);
  octomap::OcTreeNode* node = expanded.getRoot();
  while (expanded.nodeHasChildren(node)) {
    unsigned c = 0;
    while (!expanded.nodeChildExists(node, c))
      ++c;
    node = expanded.getNodeChild(node, c);
  }
  expanded.expandNode(node);
  EXPECT_FALSE(ColumnRuns(expanded).pruned());
  EXPECT_EQ(ColumnRuns(expanded).numCells(), cells.size());

  octomap::OcTree stale(*tree);  // an inner node below its children's maximum
  stale.getRoot()->setLogOdds(0.0F);
  EXPECT_FALSE(ColumnRuns(stale).pruned());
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

std::shared_ptr<octomap::OcTree> scan(const std::string& spec, double resolution = 0.05,
                                      bool condition = false) {
  MapLoadOptions options;
  options.resolution = resolution;
  options.condition = condition;
  return loadMap(spec, options);
}

// The fraction of the columns with centres in the box that hold an occupied cell whose centre
// lies in z_lo .. z_hi.
double groundFraction(const octomap::OcTree& tree, double x0, double x1, double y0, double y1,
                      double z_lo, double z_hi) {
  const double res = tree.getResolution();
  int n = 0, hit = 0;
  for (double x = x0 + 0.5 * res; x < x1; x += res) {
    for (double y = y0 + 0.5 * res; y < y1; y += res) {
      ++n;
      for (double z = (std::floor(z_lo / res) + 0.5) * res; z <= z_hi; z += res) {
        if (z < z_lo) continue;
        const octomap::OcTreeNode* node = tree.search(x, y, z);
        if (node != nullptr && tree.isNodeOccupied(node)) {
          ++hit;
          break;
        }
      }
    }
  }
  return n == 0 ? 0.0 : static_cast<double>(hit) / n;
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

// The median passes after the first evaluate only the columns next to a change: on noisy
// scans (sigma up to 20 mm across voxel boundaries, dropout, strays, occlusion, sparse points,
// the real scan) they give exactly the cells, and the counts, of passes over every column.
TEST(MapConditioning, IncrementalMedianPassesEqualFullPasses) {
  std::vector<std::pair<std::string, double>> maps = {
      {"scan:noise=0.02,dz=0.02,seed=11:builtin:flat", 0.05},
      {"scan:noise=0.02,dz=0.02,occlusion=1,stray=0.02,seed=5:builtin:rubble", 0.05},
      {"scan:noise=0.01,dropout=0.1,stray=0.01,seed=3:builtin:stairs", 0.05},
      {"scan:spacing=0.07,noise=0.005,dropout=0.3,seed=7:builtin:rescue", 0.05},
      {"scan:noise=0.02,dropout=0.2,stray=0.02,seed=9:builtin:two_level", 0.1},
      {"scan:spacing=0.04,noise=0.01,dropout=0.2,seed=5:builtin:gap:w=0.3", 0.1}};
  const std::string real_scan = std::string(TP_SHARED_DATA_DIR) + "/tvs_scan_0000_ds0.1.pcd";
  if (std::ifstream(real_scan).good()) maps.emplace_back(real_scan, 0.1);
  for (const auto& [spec, res] : maps) {
    SCOPED_TRACE(spec);
    const auto raw = scan(spec, res);
    octomap::OcTree incremental(*raw), full(*raw);
    ConditioningSettings reference;
    reference.incremental_median = false;
    const ConditioningReport a = conditionMap(incremental, {});
    const ConditioningReport b = conditionMap(full, reference);
    EXPECT_GT(a.moved, 0u);
    EXPECT_EQ(a.moved, b.moved);
    EXPECT_EQ(a.dropped, b.dropped);
    EXPECT_EQ(a.filled, b.filled);
    EXPECT_EQ(a.cells_after, b.cells_after);
    EXPECT_EQ(bytes(incremental), bytes(full));
    for (const auto& [passes, depth] : {std::pair{2, 0.2}, {5, 0.2}, {3, 0.0}, {3, 0.4}}) {
      ConditioningSettings s, r = reference;
      s.median_passes = r.median_passes = passes;
      s.solid_depth = r.solid_depth = depth;
      octomap::OcTree t1(*raw), t2(*raw);
      conditionMap(t1, s);
      conditionMap(t2, r);
      EXPECT_EQ(bytes(t1), bytes(t2)) << passes << " passes, solid depth " << depth;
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

// Issue 15's holes: scanned floors whose points are sparser than the voxels (up to about
// twice the voxel apart, when most samples have no neighbour: they are ground, not returns in
// the air) or that lost samples are continuous ground after conditioning, at its height.
TEST(MapConditioning, HolesInScannedGroundAreFilled) {
  for (const char* spec : {"scan:spacing=0.07,seed=2:builtin:flat",
                           "scan:spacing=0.06,noise=0.005,seed=3:builtin:flat",
                           "scan:spacing=0.1,noise=0.005,seed=6:builtin:flat",
                           "scan:dropout=0.6,noise=0.01,seed=4:builtin:flat"}) {
    SCOPED_TRACE(spec);
    const auto raw = scan(spec);
    // The floor's samples lie at z = 0 +- noise: its top cells are centred at -0.025 or 0.025.
    const double before = groundFraction(*raw, -1.0, 4.0, -1.5, 1.5, -0.03, 0.03);
    octomap::OcTree tree(*raw);
    const ConditioningReport report = conditionMap(tree, {});
    const double after = groundFraction(tree, -1.0, 4.0, -1.5, 1.5, -0.03, 0.03);
    std::printf("%s: ground %.3f raw, %.3f conditioned, %zu filled\n", spec, before, after,
                report.filled);
    EXPECT_LT(before, 0.97);  // the scan has holes to fill
    EXPECT_EQ(after, 1.0);
    EXPECT_GT(report.filled, 0u);
    // Nothing above the floor.
    EXPECT_EQ(groundFraction(tree, -1.0, 4.0, -1.5, 1.5, 0.07, 0.5), 0.0);
  }
}

// A floor sampled every second column (points 0.1 m apart at 0.05 m voxels: no sample has a
// neighbour) is ground and is filled; returns in the air above it, single or in pairs, are
// still dropped, and a post (a real obstacle) stays whole.
TEST(MapConditioning, SparseGroundStaysAndReturnsInTheAirAreDropped) {
  constexpr int kO = 32768, kFloor = kO;
  std::set<Cell> cells;
  for (int x = 0; x < 60; x += 2) {
    for (int y = 0; y < 60; y += 2)
      cells.emplace(kO + x, kO + y, kFloor);
  }
  const std::vector<Cell> strays = {{kO + 10, kO + 10, kFloor + 6},
                                    {kO + 31, kO + 20, kFloor + 5},
                                    {kO + 20, kO + 40, kFloor + 4},
                                    {kO + 21, kO + 40, kFloor + 4}};
  cells.insert(strays.begin(), strays.end());
  std::set<Cell> post;
  for (int x = 40; x < 43; ++x) {
    for (int y = 40; y < 43; ++y) {
      for (int z = 1; z <= 10; ++z)
        post.emplace(kO + x, kO + y, kFloor + z);
    }
  }
  cells.insert(post.begin(), post.end());
  auto tree = treeOf(cells);
  conditionMap(*tree, {});
  const auto occupied = [&](const Cell& c) {
    const octomap::OcTreeNode* node = tree->search(keyOf(c));
    return node != nullptr && tree->isNodeOccupied(node);
  };
  for (const Cell& c : strays)
    EXPECT_FALSE(occupied(c)) << std::get<0>(c) - kO << ", " << std::get<1>(c) - kO;
  for (const Cell& c : post)
    EXPECT_TRUE(occupied(c)) << std::get<2>(c) - kFloor;
  int floor = 0, inner = 0;
  for (int x = 1; x < 58; ++x) {
    for (int y = 1; y < 58; ++y) {
      if (x >= 39 && x <= 43 && y >= 39 && y <= 43) continue;  // the post and its foot
      ++inner;
      floor += occupied({kO + x, kO + y, kFloor});
    }
  }
  EXPECT_EQ(floor, inner);
}

// A 0.3 m trench (builtin:gap) stays a trench at 0.05 and 0.1 m voxels, noise and all, while
// the floor on either side is filled: conditioning adds nothing near the floor's level inside
// it (at 0.1 m the trench leaves one empty column; its rims are walls).
TEST(MapConditioning, GapsWiderThanTheMaxHoleStay) {
  for (const double res : {0.05, 0.1}) {
    SCOPED_TRACE("resolution " + std::to_string(res));
    const char* spec = "scan:spacing=0.04,noise=0.01,dropout=0.2,seed=5:builtin:gap:w=0.3";
    const auto raw = scan(spec, res);
    const auto map = scan(spec, res, /*condition=*/true);
    // The trench spans x 2.0 .. 2.3; the floor is at z = 0, its top cells centred at +-res / 2.
    const double inside = groundFraction(*map, 2.0 + res, 2.3 - res, -1.5, 1.5, -0.15, 0.15);
    EXPECT_EQ(inside, groundFraction(*raw, 2.0 + res, 2.3 - res, -1.5, 1.5, -0.15, 0.15));
    EXPECT_LE(inside, 0.02);  // a few noisy samples of the far wall
    // Holes next to the rims stay (a rim is no support); the floor beyond is whole.
    EXPECT_EQ(groundFraction(*map, 0.0, 1.8, -1.5, 1.5, -0.06, 0.06), 1.0);
    EXPECT_EQ(groundFraction(*map, 2.5, 4.0, -1.5, 1.5, -0.06, 0.06), 1.0);
  }
}

// Floating returns (dust, spray, a stray two-voxel return 0.2-0.3 m above the floor, as the
// real scan has beside its vegetation) are dropped, so neither the graph nor the physics sees
// them; what the robot really collides with stays: a trunk standing on the floor, a branch
// joined to it, and a roof or canopy over free space (larger than a return, whatever its
// height). At the real scan's 0.1 m voxels.
TEST(MapConditioning, FloatingReturnsAreDroppedAndRealObstaclesKept) {
  octomap::OcTree tree(0.1);
  const auto set = [&tree](int x, int y, int z) {
    tree.setNodeValue(keyOf({x, y, z}), tree.getClampingThresMaxLog(), true);
  };
  const int x0 = 32768 - 20, y0 = 32768 - 20, floor_z = 32768;  // the floor's top cell
  for (int x = x0; x < x0 + 40; ++x)
    for (int y = y0; y < y0 + 40; ++y)
      for (int z = floor_z - 2; z <= floor_z; ++z)
        set(x, y, z);
  // A stray return: three cells 0.2-0.3 m above the floor's top, free space under it (each
  // with two neighbours, so the isolated-return rule keeps it).
  set(x0 + 10, y0 + 10, floor_z + 3);
  set(x0 + 11, y0 + 10, floor_z + 3);
  set(x0 + 10, y0 + 11, floor_z + 3);
  // A trunk, 1.5 m on the floor, with a one-cell branch beside it at 1 m.
  for (int z = floor_z + 1; z <= floor_z + 15; ++z)
    set(x0 + 20, y0 + 20, z);
  set(x0 + 21, y0 + 21, floor_z + 10);
  // A roof 0.6 m above the floor (what the 0.32 m robot drives under), 1 x 1 m.
  for (int x = x0 + 26; x < x0 + 36; ++x)
    for (int y = y0 + 26; y < y0 + 36; ++y)
      set(x, y, floor_z + 6);
  tree.updateInnerOccupancy();
  tree.prune();
  const auto occupied = [&tree](int x, int y, int z) {
    const octomap::OcTreeNode* n = tree.search(keyOf({x, y, z}));
    return n != nullptr && tree.isNodeOccupied(n);
  };
  const ConditioningReport report = conditionMap(tree, {});
  EXPECT_EQ(report.floating, 3u);
  EXPECT_FALSE(occupied(x0 + 10, y0 + 10, floor_z + 3));
  EXPECT_FALSE(occupied(x0 + 11, y0 + 10, floor_z + 3));
  EXPECT_FALSE(occupied(x0 + 10, y0 + 11, floor_z + 3));
  EXPECT_FALSE(occupied(x0 + 10, y0 + 10, floor_z + 1));  // nothing left under it either
  for (int z = floor_z + 1; z <= floor_z + 14; ++z)
    EXPECT_TRUE(occupied(x0 + 20, y0 + 20, z)) << z;
  EXPECT_TRUE(occupied(x0 + 21, y0 + 21, floor_z + 10));
  for (int x = x0 + 26; x < x0 + 36; ++x)
    for (int y = y0 + 26; y < y0 + 36; ++y)
      EXPECT_TRUE(occupied(x, y, floor_z + 6)) << x << " " << y;

  // Off, the return stays (made solid 0.2 m down as any top is).
  octomap::OcTree kept(0.1);
  for (int x = x0; x < x0 + 40; ++x)
    for (int y = y0; y < y0 + 40; ++y)
      kept.setNodeValue(keyOf({x, y, floor_z}), kept.getClampingThresMaxLog(), true);
  kept.setNodeValue(keyOf({x0 + 10, y0 + 10, floor_z + 3}), kept.getClampingThresMaxLog(), true);
  kept.setNodeValue(keyOf({x0 + 11, y0 + 10, floor_z + 3}), kept.getClampingThresMaxLog(), true);
  kept.setNodeValue(keyOf({x0 + 10, y0 + 11, floor_z + 3}), kept.getClampingThresMaxLog(), true);
  kept.updateInnerOccupancy();
  ConditioningSettings off;
  off.max_floating_cells = 0;
  EXPECT_EQ(conditionMap(kept, off).floating, 0u);
  const octomap::OcTreeNode* stray = kept.search(keyOf({x0 + 10, y0 + 10, floor_z + 3}));
  EXPECT_TRUE(stray != nullptr && kept.isNodeOccupied(stray));
}

TEST(MapConditioning, BadSettingsAreTypedErrors) {
  octomap::OcTree tree(*loadMap("builtin:flat"));
  ConditioningSettings s;
  s.max_hole = -0.1;
  EXPECT_THROW(conditionMap(tree, s), Error);
  s.max_hole = std::nan("");
  EXPECT_THROW(conditionMap(tree, s), Error);
  s = {};
  s.solid_depth = -1.0;
  EXPECT_THROW(conditionMap(tree, s), Error);
  s = {};
  s.max_floating_cells = -1;
  EXPECT_THROW(conditionMap(tree, s), Error);
  s = {};
  s.floating_gap = std::nan("");
  EXPECT_THROW(conditionMap(tree, s), Error);
}

}  // namespace
}  // namespace tracked_planner::terrain
