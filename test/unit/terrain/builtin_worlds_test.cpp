#include <gtest/gtest.h>

#include <sstream>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_summary.h"

namespace tracked_planner::terrain {
namespace {

bool occupiedAt(const octomap::OcTree& tree, double x, double y, double z) {
  const octomap::OcTreeNode* node = tree.search(x, y, z);
  return node != nullptr && tree.isNodeOccupied(node);
}

// Highest occupied voxel centre in the column through (x, y), scanning down from 3 m.
double columnTop(const octomap::OcTree& tree, double x, double y) {
  const double r = tree.getResolution();
  for (int k = static_cast<int>(3.0 / r); k > static_cast<int>(-1.0 / r); --k) {
    const double z = (k + 0.5) * r;
    if (occupiedAt(tree, x, y, z)) return z;
  }
  return -10.0;
}

TEST(BuiltinWorlds, StepOccupiesExpectedCells) {
  const BuiltinWorld world = makeBuiltinWorld("step:h=0.15", 0.05);
  const auto& tree = *world.tree;
  // Beyond x = 2 the voxels centred at z = 0.025, 0.075, 0.125 are occupied, 0.175 is not.
  for (double x : {2.025, 3.0, 4.975, 8.0}) {
    for (double y : {-1.975, 0.025, 1.975}) {
      EXPECT_TRUE(occupiedAt(tree, x, y, 0.025)) << x << "," << y;
      EXPECT_TRUE(occupiedAt(tree, x, y, 0.075)) << x << "," << y;
      EXPECT_TRUE(occupiedAt(tree, x, y, 0.125)) << x << "," << y;
      EXPECT_FALSE(occupiedAt(tree, x, y, 0.175)) << x << "," << y;
    }
  }
  // Before it, the ground's top voxel is centred at z = -0.025 and nothing is above it.
  for (double x : {-2.975, 0.025, 1.975}) {
    EXPECT_TRUE(occupiedAt(tree, x, 0.025, -0.025));
    EXPECT_FALSE(occupiedAt(tree, x, 0.025, 0.025));
  }
  // The step's face is closed down to the ground: no hollow under the edge.
  EXPECT_TRUE(occupiedAt(tree, 2.025, 0.025, -0.025));
  EXPECT_NEAR(world.goal.z(), 0.15, 1e-9);
  EXPECT_NEAR(world.start.z(), 0.0, 1e-9);
}

TEST(BuiltinWorlds, FlatGroundTopIsZeroAndSpansTheConventionalExtent) {
  const BuiltinWorld world = makeBuiltinWorld("flat", 0.05);
  const MapSummary s = summarizeMap(*world.tree);
  EXPECT_NEAR(s.max.z(), 0.0, 1e-9);
  EXPECT_LE(s.min.x(), -1.0);
  EXPECT_GE(s.max.x(), 11.0);  // flat-far goals at 10 m fit
  EXPECT_LE(s.min.y(), -2.0);
  EXPECT_GE(s.max.y(), 2.0);
  EXPECT_NEAR(columnTop(*world.tree, 0.0, 0.0), -0.025, 1e-9);
}

TEST(BuiltinWorlds, StairsRiseByStep) {
  const BuiltinWorld world = makeBuiltinWorld("stairs:n=3,rise=0.1,run=0.4", 0.05);
  EXPECT_NEAR(columnTop(*world.tree, 1.9, 0.0), -0.025, 1e-6);
  EXPECT_NEAR(columnTop(*world.tree, 2.2, 0.0), 0.075, 1e-6);
  EXPECT_NEAR(columnTop(*world.tree, 2.6, 0.0), 0.175, 1e-6);
  EXPECT_NEAR(columnTop(*world.tree, 3.0, 0.0), 0.275, 1e-6);
  EXPECT_NEAR(columnTop(*world.tree, 6.0, 0.0), 0.275, 1e-6);
  EXPECT_NEAR(world.goal.z(), 0.3, 1e-9);
}

TEST(BuiltinWorlds, RampFollowsItsAngle) {
  const BuiltinWorld world = makeBuiltinWorld("ramp:angle=20,length=2", 0.05);
  const double slope = std::tan(20.0 * M_PI / 180.0);
  for (double x : {2.5, 3.0, 3.5}) {
    EXPECT_NEAR(columnTop(*world.tree, x + 0.025, 0.025), (x + 0.025 - 2.0) * slope, 0.05) << x;
  }
  EXPECT_NEAR(world.goal.z(), 2.0 * std::sin(20.0 * M_PI / 180.0), 1e-6);
}

TEST(BuiltinWorlds, TwoLevelHasAFloorOverAFloor) {
  const BuiltinWorld world = makeBuiltinWorld("two_level", 0.05);
  // At x = 6 there is ground (top voxel -0.025) and an upper floor (top voxel 0.975) with free
  // space between them.
  EXPECT_TRUE(occupiedAt(*world.tree, 6.025, 0.025, 0.975));
  EXPECT_TRUE(occupiedAt(*world.tree, 6.025, 0.025, -0.025));
  EXPECT_FALSE(occupiedAt(*world.tree, 6.025, 0.025, 0.4));
  EXPECT_NEAR(world.goal.z(), 1.0, 1e-9);
}

TEST(BuiltinWorlds, RubbleIsDeterministicPerSeed) {
  auto bytes = [](const std::string& spec) {
    std::ostringstream out;
    makeBuiltinWorld(spec, 0.05).tree->writeBinaryConst(out);
    return out.str();
  };
  EXPECT_EQ(bytes("rubble:seed=3"), bytes("rubble:seed=3"));
  EXPECT_NE(bytes("rubble:seed=3"), bytes("rubble:seed=4"));
  const MapSummary s = summarizeMap(*makeBuiltinWorld("rubble:seed=3", 0.05).tree);
  EXPECT_GT(s.max.z(), 0.05);
  EXPECT_LE(s.max.z(), 0.2);
}

TEST(BuiltinWorlds, RescueGoalIsOnTopOfTheStairs) {
  const BuiltinWorld world = makeBuiltinWorld("rescue", 0.05);
  // A 0.25 m step at x = 2 m, a landing, three 0.17 / 0.28 m stairs from x = 3.4 m up to the
  // goal platform at 0.76 m.
  EXPECT_NEAR(world.start.z(), 0.0, 1e-9);
  EXPECT_NEAR(world.goal.z(), 0.76, 1e-9);
  EXPECT_NEAR(columnTop(*world.tree, 1.9, 0.0), -0.025, 1e-6);
  EXPECT_NEAR(columnTop(*world.tree, 2.1, 0.0), 0.225, 1e-6);
  EXPECT_NEAR(columnTop(*world.tree, 3.3, 1.5), 0.225, 1e-6);
  EXPECT_NEAR(columnTop(*world.tree, 3.5, 0.0), 0.375, 1e-6);
  EXPECT_NEAR(columnTop(*world.tree, 3.8, 0.0), 0.575, 1e-6);
  EXPECT_NEAR(columnTop(*world.tree, 4.1, 0.0), 0.725, 1e-6);
  EXPECT_NEAR(columnTop(*world.tree, 5.0, 0.0), 0.725, 1e-6);
}

TEST(BuiltinWorlds, BadSpecsAreTypedErrors) {
  for (const char* spec : {"nope", "step:h=abc", "step:q=1", "step:h=nan", "step:h=-1",
                           "stairs:n=0", "ramp:angle=89", "flat:xmax=1", "step:h"}) {
    try {
      makeBuiltinWorld(spec, 0.05);
      ADD_FAILURE() << spec << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::kInvalidInput) << spec;
      EXPECT_NE(std::string(e.what()).find("builtin world"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(makeBuiltinWorld("flat", -0.05), Error);
  EXPECT_THROW(makeBuiltinWorld("flat", 0.0), Error);
}

TEST(BuiltinWorlds, EveryNameBuilds) {
  for (const auto& name : builtinWorldNames()) {
    const BuiltinWorld world = makeBuiltinWorld(name, 0.1);
    EXPECT_GT(summarizeMap(*world.tree).occupied_leaves, 0u) << name;
    EXPECT_TRUE(world.goal.allFinite()) << name;
  }
}

}  // namespace
}  // namespace tracked_planner::terrain
