#include <gtest/gtest.h>

#include <cmath>

#include "test_robots.h"
#include "test_worlds.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/traversability/normal_estimation.h"
#include "tracked_planner/traversability/occupancy_columns.h"
#include "tracked_planner/traversability/surface_extraction.h"
#include "tracked_planner/traversability/terrain_classification.h"

namespace tracked_planner::traversability {
namespace {

using test::addGround;
using test::fillBox;
using test::finish;

size_t pointsInColumn(const Surface& s, const OccupancyColumns& c, double x, double y) {
  int cx = 0, cy = 0;
  if (!c.columnOf(x, y, &cx, &cy)) return 0;
  const size_t col = c.index(cx, cy);
  return s.column_begin[col + 1] - s.column_begin[col];
}

TEST(Surface, FlatGroundGivesOnePointPerColumnAtTheTop) {
  octomap::OcTree tree(0.1);
  addGround(tree, 0.0, 2.0, 0.0, 1.0);
  finish(tree);
  const auto columns = OccupancyColumns::fromOctree(tree);
  EXPECT_EQ(columns.numOccupiedVoxels(), 20u * 10u * 2u);
  EXPECT_EQ(columns.numRuns(), 200u);
  const Surface s = extractSurface(tree, columns, {});
  ASSERT_EQ(s.size(), 200u);
  for (size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s.points[i].z(), 0.0, 1e-5);
    EXPECT_TRUE(std::isinf(s.clearance[i]));
  }
}

TEST(Surface, FloorUnderAFloorIsKeptLowCeilingIsNot) {
  octomap::OcTree tree(0.1);
  addGround(tree, 0.0, 3.0, 0.0, 1.0);
  fillBox(tree, {0.0, 0.0, 0.8}, {1.0, 1.0, 1.0});  // floor with 0.8 m headroom
  fillBox(tree, {2.0, 0.0, 0.3}, {3.0, 1.0, 0.5});  // slab with 0.3 m headroom
  finish(tree);
  const auto columns = OccupancyColumns::fromOctree(tree);
  const Surface s = extractSurface(tree, columns, {});
  EXPECT_EQ(pointsInColumn(s, columns, 0.55, 0.55), 2u);  // ground and upper floor
  EXPECT_EQ(pointsInColumn(s, columns, 1.55, 0.55), 1u);  // open ground
  EXPECT_EQ(pointsInColumn(s, columns, 2.55, 0.55), 1u);  // only the slab top
  int cx = 0, cy = 0;
  ASSERT_TRUE(columns.columnOf(0.55, 0.55, &cx, &cy));
  const uint32_t lower = s.column_begin[columns.index(cx, cy)];
  EXPECT_NEAR(s.points[lower].z(), 0.0, 1e-5);
  EXPECT_NEAR(s.clearance[lower], 0.8, 1e-5);
  EXPECT_NEAR(s.points[lower + 1].z(), 1.0, 1e-5);
}

TEST(Surface, UnknownSpaceCanBeTreatedAsOccupied) {
  octomap::OcTree tree(0.1);
  addGround(tree, 0.0, 2.0, 0.0, 1.0);
  finish(tree);
  TraversabilitySettings conservative;
  conservative.unknown_is_free = false;
  const auto columns = OccupancyColumns::fromOctree(tree);
  EXPECT_THROW(extractSurface(tree, columns, conservative), Error);  // nothing known free

  // Mark the air above half of the ground as known free.
  for (double x = 0.05; x < 1.0; x += 0.1) {
    for (double y = 0.05; y < 1.0; y += 0.1) {
      for (double z = 0.05; z < 1.0; z += 0.1)
        tree.updateNode(x, y, z, false);
    }
  }
  const auto columns2 = OccupancyColumns::fromOctree(tree);
  const Surface s = extractSurface(tree, columns2, conservative);
  EXPECT_EQ(s.size(), 100u);
  for (const auto& p : s.points)
    EXPECT_LT(p.x(), 1.0);
}

TEST(Surface, NormalsAndClassesOnARampAndAWall) {
  const double res = 0.05;
  octomap::OcTree tree(res);
  addGround(tree, -2.0, 4.0, -2.0, 2.0);
  // A 20 degree ramp rising along +x for x in [0, 2].
  for (double x = 0.0; x < 2.0; x += res) {
    fillBox(tree, {x, -2.0, 0.0}, {x + res, 2.0, (x + res) * std::tan(20.0 * M_PI / 180.0)});
  }
  fillBox(tree, {-2.0, -2.0, 0.0}, {-1.5, 2.0, 1.0});  // a wall at the back
  finish(tree);
  const TraversabilitySettings s;
  const auto columns = OccupancyColumns::fromOctree(tree);
  const Surface surface = extractSurface(tree, columns, s);
  const SurfaceNormals normals = estimateNormals(surface, columns, s);
  const TerrainAttributes a = classifyTerrain(surface, normals, columns, s);

  auto vertexAt = [&](double x, double y) {
    int cx = 0, cy = 0;
    EXPECT_TRUE(columns.columnOf(x, y, &cx, &cy));
    return surface.column_begin[columns.index(cx, cy)];
  };
  const uint32_t flat = vertexAt(-0.8, 0.0);
  EXPECT_EQ(a.classes[flat], TerrainClass::kFlat);
  EXPECT_NEAR(a.cost[flat], 1.0, 1e-3);
  EXPECT_NEAR(normals.normals[flat].z(), 1.0, 1e-4);

  const uint32_t ramp = vertexAt(1.0, 0.0);
  EXPECT_EQ(a.classes[ramp], TerrainClass::kSlope);
  EXPECT_NEAR(a.slope_deg[ramp], 20.0, 3.0);
  EXPECT_GT(a.cost[ramp], 1.0);

  EXPECT_EQ(a.classes[vertexAt(-1.4, 0.0)], TerrainClass::kObstacle);  // against the wall
  EXPECT_TRUE(std::isinf(a.cost[vertexAt(-1.4, 0.0)]));
  EXPECT_NE(a.classes[vertexAt(-1.1, 0.0)], TerrainClass::kObstacle);  // half a width away
}

// A tree's columns, surface and normals under `s`, and its surface point at (x, y).
struct Scene {
  Scene(const octomap::OcTree& tree, const TraversabilitySettings& s, double x, double y)
      : columns(OccupancyColumns::fromOctree(tree)),
        surface(extractSurface(tree, columns, s)),
        normals(estimateNormals(surface, columns, s)) {
    int cx = 0, cy = 0;
    EXPECT_TRUE(columns.columnOf(x, y, &cx, &cy));
    point = surface.column_begin[columns.index(cx, cy)];
  }
  TerrainAttributes classify(const TraversabilitySettings& s) const {
    return classifyTerrain(surface, normals, columns, s);
  }
  OccupancyColumns columns;
  Surface surface;
  SurfaceNormals normals;
  uint32_t point = 0;
};

// The footprint rectangle along a heading: a post 0.4-0.6 m ahead of a point is outside the
// half-width disc (the point stays traversable) but inside the 1.2 m footprint headed at it,
// so that heading is blocked and the one across it is not.
TEST(Surface, AHeadingIsBlockedWhenThePostIsInItsFootprint) {
  const double res = 0.05;
  octomap::OcTree tree(res);
  addGround(tree, -2.0, 2.0, -2.0, 2.0);
  fillBox(tree, {0.4, -0.1, 0.0}, {0.6, 0.1, 0.6});  // a post (a trunk, a bush) 0.6 m tall
  finish(tree);
  TraversabilitySettings s;
  s.heading_footprint = true;
  s.footprint_length = 1.2;
  s.footprint_width = 0.62;
  const Scene scene(tree, s, 0.0, 0.0);
  const uint32_t v = scene.point;
  const TerrainAttributes a = scene.classify(s);
  EXPECT_TRUE(a.traversable(v));
  EXPECT_TRUE(a.blocked_headings[v] & (1u << headingBin(0.0)));        // towards the post
  EXPECT_TRUE(a.blocked_headings[v] & (1u << headingBin(M_PI)));       // backing onto it
  EXPECT_FALSE(a.blocked_headings[v] & (1u << headingBin(M_PI / 2)));  // across it
  EXPECT_EQ(headingBin(-M_PI / 2), headingBin(M_PI / 2));
  s.heading_footprint = false;
  EXPECT_EQ(scene.classify(s).blocked_headings[v], 0u);
}

// The underbody check per heading: a 0.15 m block 0.2-0.25 m ahead of a point (above the
// chassis' 0.125 m limit, below max_step) lies under the 0.46 x 0.28 m chassis headed at it
// (within its bin: 0.51 x 0.36 m), not under the chassis turned across it; the disc of the
// chassis' half diagonal would block the point.
TEST(Surface, AnUnderbodyBumpBlocksTheHeadingsWhoseChassisCoversIt) {
  const double res = 0.05;
  octomap::OcTree tree(res);
  addGround(tree, -2.0, 2.0, -2.0, 2.0);
  fillBox(tree, {0.225, -0.025, 0.0}, {0.275, 0.025, 0.15});
  finish(tree);
  TraversabilitySettings s = withRobotLimits({}, test::flipperRobot());
  const Scene scene(tree, s, 0.0, 0.0);
  const uint32_t v = scene.point;
  const TerrainAttributes a = scene.classify(s);
  EXPECT_TRUE(a.traversable(v));
  EXPECT_TRUE(a.blocked_headings[v] & (1u << headingBin(0.0)));        // over the block
  EXPECT_FALSE(a.blocked_headings[v] & (1u << headingBin(M_PI / 2)));  // beside it
  s.underbody_length = 0.0;
  s.underbody_width = 0.0;
  EXPECT_FALSE(scene.classify(s).traversable(v));
  s.underbody_clearance = 0.0;  // no underbody check
  EXPECT_EQ(scene.classify(s).blocked_headings[v], 0u);
}

TerrainAttributes classifyWithDefaultRobot(const octomap::OcTree& tree, bool track_support,
                                           const OccupancyColumns& columns, Surface* surface) {
  TraversabilitySettings s;
  s.track_support = track_support;
  s.footprint_length = 1.2;
  s.footprint_width = 0.62;
  s.max_step = 0.25;
  s.max_gap = 0.55;
  *surface = extractSurface(tree, columns, s);
  return classifyTerrain(*surface, estimateNormals(*surface, columns, s), columns, s);
}

uint32_t pointAt(const Surface& surface, const OccupancyColumns& columns, double x, double y) {
  int cx = 0, cy = 0;
  EXPECT_TRUE(columns.columnOf(x, y, &cx, &cy));
  return surface.column_begin[columns.index(cx, cy)];
}

// Beside a hole (a scan's shadow, a drop) the half-width disc holds enough ground, but headed
// along the hole's rim one track has none under it: the robot tips in. Across the rim both
// tracks find ground behind and ahead of the centre, and a track over a run shorter than
// max_gap is carried.
TEST(Surface, ATrackAlongAHoleBlocksItsHeading) {
  octomap::OcTree tree(0.05);
  addGround(tree, -2.0, 2.0, -2.0, 0.15);  // nothing beyond y = 0.15
  finish(tree);
  const auto columns = OccupancyColumns::fromOctree(tree);
  Surface surface;
  const TerrainAttributes a = classifyWithDefaultRobot(tree, true, columns, &surface);
  const uint32_t rim = pointAt(surface, columns, 0.0, 0.0);
  ASSERT_TRUE(a.traversable(rim)) << "support " << a.support[rim];
  EXPECT_TRUE(a.blocked_headings[rim] & (1u << headingBin(0.0)));        // along the rim
  EXPECT_FALSE(a.blocked_headings[rim] & (1u << headingBin(M_PI / 2)));  // across it
  const uint32_t inside = pointAt(surface, columns, 0.0, -0.3);
  EXPECT_EQ(a.blocked_headings[inside], 0u);  // both tracks on the ground at every heading
  EXPECT_EQ(classifyWithDefaultRobot(tree, false, columns, &surface).blocked_headings[rim], 0u);
}

// A scan sparser than the voxels leaves every third column empty: each track still finds
// ground along its whole length, so no heading is blocked.
TEST(Surface, SparseGroundCarriesBothTracks) {
  const double res = 0.1;
  octomap::OcTree tree(res);
  for (int i = -20; i < 20; ++i) {
    for (int j = -20; j < 20; ++j) {
      if ((i + j + 60) % 3 == 0) continue;
      fillBox(tree, {i * res, j * res, -0.2}, {(i + 1) * res, (j + 1) * res, 0.0});
    }
  }
  finish(tree);
  const auto columns = OccupancyColumns::fromOctree(tree);
  Surface surface;
  const TerrainAttributes a = classifyWithDefaultRobot(tree, true, columns, &surface);
  const uint32_t v = pointAt(surface, columns, 0.05, 0.05);
  ASSERT_TRUE(a.traversable(v)) << "support " << a.support[v];
  EXPECT_EQ(a.blocked_headings[v], 0u);
}

// Before a 0.25 m step (max_step) the normal leans with the step's edge (24 degrees 0.125 m
// from it), and its plane extrapolated over the footprint's 0.6 m behind passes 0.27 m under the
// floor there: the floor itself stood in the body band and blocked the head-on climb (plans on
// step-25cm took 6x the propagations). The rectangles' band starts no lower than the point's
// own height.
TEST(Surface, TheFloorBehindAStepsFootDoesNotBlockTheClimb) {
  const double res = 0.05;
  octomap::OcTree tree(res);
  addGround(tree, -2.0, 2.0, -2.0, 2.0);
  fillBox(tree, {0.0, -2.0, 0.0}, {2.0, 2.0, 0.25});
  finish(tree);
  TraversabilitySettings s;
  s.heading_footprint = true;
  s.footprint_length = 1.2;
  s.footprint_width = 0.62;
  s.max_step = 0.25;
  s.max_slope_deg = 40.0;  // the shipped robot's limits
  const auto columns = OccupancyColumns::fromOctree(tree);
  const Surface surface = extractSurface(tree, columns, s);
  const SurfaceNormals normals = estimateNormals(surface, columns, s);
  int cx = 0, cy = 0;
  const TerrainAttributes a = classifyTerrain(surface, normals, columns, s);
  ASSERT_TRUE(columns.columnOf(-0.125, 0.0, &cx, &cy));
  const uint32_t v = surface.column_begin[columns.index(cx, cy)];
  ASSERT_GT(std::acos(normals.normals[v].z()), 0.35) << "the foot's normal does not lean";
  ASSERT_TRUE(a.traversable(v));
  EXPECT_FALSE(a.blocked_headings[v] & (1u << headingBin(0.0)));
}

}  // namespace
}  // namespace tracked_planner::traversability
