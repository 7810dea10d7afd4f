#include <gtest/gtest.h>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/surface_placement.h"

namespace tracked_planner::terrain {
namespace {

Status statusOf(const octomap::OcTree& tree, const Eigen::Vector3d& p,
                const PlacementOptions& options, std::string* message) {
  try {
    placeOnSurface(tree, p, options);
  } catch (const Error& e) {
    *message = e.what();
    return e.status();
  }
  return Status::kExactSolution;
}

TEST(SurfacePlacement, StartsWithinTheToleranceGoOnTheFloor) {
  const auto world = makeBuiltinWorld("flat", 0.05);
  for (double z : {-0.2, -0.1, -0.02, 0.0, 0.05, 0.2}) {
    const PlacedPoint p = placeOnSurface(*world.tree, Eigen::Vector3d(0.3, -0.4, z), {});
    EXPECT_NEAR(p.position.z(), 0.0, 1e-9) << z;
    EXPECT_NEAR(p.moved, -z, 1e-9);
    EXPECT_EQ(p.position.x(), 0.3);
    EXPECT_EQ(p.position.y(), -0.4);
  }
}

TEST(SurfacePlacement, ScannedFloorIsFoundAtItsPointsHeight) {
  MapLoadOptions options;
  options.resolution = 0.05;
  const auto tree = loadMap("scan:noise=0.01,seed=4:builtin:flat", options);
  // The points lie around z = 0; their voxels' tops (the contact) around 0.05.
  for (double z : {-0.2, 0.0, 0.2}) {
    const PlacedPoint p = placeOnSurface(*tree, Eigen::Vector3d(0.0, 0.0, z), {});
    EXPECT_GE(p.position.z(), 0.0) << z;
    EXPECT_LE(p.position.z(), 0.1 + 1e-9) << z;
  }
}

TEST(SurfacePlacement, UnderASecondLevelTheNearerSurfaceWins) {
  // two_level: ground z = 0 everywhere, an upper floor from x = 4.75 m with its top at 1 m.
  const auto world = makeBuiltinWorld("two_level", 0.05);
  PlacementOptions wide;
  wide.tolerance = 0.6;
  EXPECT_NEAR(placeOnSurface(*world.tree, {6.0, 3.0, 0.4}, wide).position.z(), 0.0, 1e-9);
  EXPECT_NEAR(placeOnSurface(*world.tree, {6.0, 3.0, 0.6}, wide).position.z(), 1.0, 1e-9);
  EXPECT_NEAR(placeOnSurface(*world.tree, {6.0, 3.0, 0.15}, {}).position.z(), 0.0, 1e-9);
  EXPECT_NEAR(placeOnSurface(*world.tree, {6.0, 3.0, 0.85}, {}).position.z(), 1.0, 1e-9);
}

TEST(SurfacePlacement, OffTheMapOrNothingNearIsInvalidStartWithTheReason) {
  const auto world = makeBuiltinWorld("flat", 0.05);
  std::string why;
  EXPECT_EQ(statusOf(*world.tree, {50.0, 0.0, 0.0}, {}, &why), Status::kInvalidStart);
  EXPECT_NE(why.find("off the map"), std::string::npos) << why;
  EXPECT_EQ(statusOf(*world.tree, {0.0, 0.0, 0.45}, {}, &why), Status::kInvalidStart);
  EXPECT_NE(why.find("no surface within"), std::string::npos) << why;
  EXPECT_EQ(statusOf(*world.tree, {0.0, 0.0, -0.5}, {}, &why), Status::kInvalidStart);
  EXPECT_EQ(statusOf(*world.tree, {NAN, 0.0, 0.0}, {}, &why), Status::kInvalidStart);
  PlacementOptions bad;
  bad.tolerance = -1.0;
  EXPECT_EQ(statusOf(*world.tree, {0.0, 0.0, 0.0}, bad, &why), Status::kInvalidInput);
}

}  // namespace
}  // namespace tracked_planner::terrain
