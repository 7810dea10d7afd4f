// Acceptance tests of the terrain heuristic on builtin and hand-built worlds (issue 4).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "test_robots.h"
#include "test_worlds.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/traversability/heuristic.h"

namespace tracked_planner::traversability {
namespace {

using test::addGround;
using test::fillBox;
using test::finish;

Status statusOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.status();
  }
  return Status::kOk;
}

TEST(HeuristicWorlds, FlatIsWithinFivePercentOfEuclidean) {
  for (double res : {0.1, 0.05}) {
    SCOPED_TRACE("resolution " + std::to_string(res));
    const auto world = terrain::makeBuiltinWorld("flat", res);
    const Heuristic h = buildHeuristic(*world.tree, world.goal, 0.0);
    EXPECT_LT((h.goal() - world.goal).norm(), res);
    // At the vertices (the lookup returns the label of the nearest one) but along the map's
    // edge, where a track has no ground beside it (Surface.ATrackAlongAHoleBlocksItsHeading).
    int checked = 0;
    const auto& pos = h.graph().positions();
    double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
    world.tree->getMetricMin(x0, y0, z0);
    world.tree->getMetricMax(x1, y1, z1);
    for (size_t i = 0; i < pos.size(); i += 37) {
      const Eigen::Vector3d p = pos[i].cast<double>();
      const double d = (p - h.goal()).norm();
      if (d < 1.0) continue;  // relative error is meaningless next to the goal
      if (std::min({p.x() - x0, x1 - p.x(), p.y() - y0, y1 - p.y()}) < 0.5) continue;
      const double v = h.h(p);
      ASSERT_TRUE(std::isfinite(v)) << "at " << p.transpose();
      EXPECT_NEAR(v, d, 0.05 * d) << "at " << p.transpose();
      ++checked;
    }
    // Anywhere on the ground (off-vertex queries add at most half a voxel diagonal).
    for (double x = -2.5; x <= 12.5; x += 0.7) {
      for (double y = -3.5; y <= 3.5; y += 0.7) {
        const Eigen::Vector3d p(x, y, 0.0);
        const double d = (p - h.goal()).norm();
        if (d < 2.0) continue;
        EXPECT_NEAR(h.h(p), d, 0.05 * d + 0.75 * res) << "at " << x << ", " << y;
      }
    }
    EXPECT_GT(checked, 100);
  }
}

// Shortest path from a to b around a disc of radius r at c (a and b on the same side).
double pathAroundDisc(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                      double r) {
  const double da = (a - c).norm(), db = (b - c).norm();
  const double phi = std::acos((a - c).dot(b - c) / (da * db));  // angle on the open side
  const double wrap = 2.0 * M_PI - phi - std::acos(r / da) - std::acos(r / db);
  return std::sqrt(da * da - r * r) + std::sqrt(db * db - r * r) + r * std::max(0.0, wrap);
}

TEST(HeuristicWorlds, WallWithGapGivesTheDetour) {
  const double res = 0.1;
  octomap::OcTree tree(res);
  addGround(tree, -5.0, 5.0, -5.0, 5.0);
  // 1 m high wall, one voxel thick, along y at x = 0.05, with a gap for y in [2, 3].
  fillBox(tree, {0.0, -5.0, 0.0}, {0.1, 2.0, 1.0});
  fillBox(tree, {0.0, 3.0, 0.0}, {0.1, 5.0, 1.0});
  finish(tree);

  TraversabilitySettings s;
  s.proximity_weight = 0.0;  // pure geometry: the robot may brush the inflated wall
  const Heuristic h = buildHeuristic(tree, {3.0, 0.0, 0.0}, 0.0, s);
  const Eigen::Vector3d behind(-3.05, 0.05, 0.0);  // a vertex: no lookup tie
  const double value = h.h(behind);
  ASSERT_TRUE(std::isfinite(value));

  // The robot's centre keeps half its width from the wall: the path bends around the gap's
  // lower edge (wall voxel centre (0.05, 1.95)) at that radius.
  const double r = 0.5 * s.footprint_width;
  const double expected = pathAroundDisc(behind.head<2>(), h.goal().head<2>(), {0.05, 1.95}, r);
  EXPECT_GT(expected, 7.0);  // far longer than the 6 m straight line through the wall
  EXPECT_NEAR(value, expected, 2.0 * res) << "expected detour " << expected;

  // Without the gap the far side is cut off.
  octomap::OcTree closed(res);
  addGround(closed, -5.0, 5.0, -5.0, 5.0);
  fillBox(closed, {0.0, -5.0, 0.0}, {0.1, 5.0, 1.0});
  finish(closed);
  const Heuristic hc = buildHeuristic(closed, {3.0, 0.0, 0.0}, 0.0, s);
  EXPECT_TRUE(std::isinf(hc.h(behind)));
}

TEST(HeuristicWorlds, StepBelowMaxIsConnectedAboveIsNot) {
  const TraversabilitySettings s;  // max_step 0.2
  for (double res : {0.1, 0.05}) {
    SCOPED_TRACE("resolution " + std::to_string(res));
    const auto low = terrain::makeBuiltinWorld("step:h=0.15", res);
    const Heuristic hl = buildHeuristic(*low.tree, low.goal, 0.0, s);
    const double v = hl.h(low.start.head<3>());
    ASSERT_TRUE(std::isfinite(v));
    EXPECT_GE(v, (hl.goal() - low.start.head<3>()).norm() - 0.05);
    EXPECT_LT(v, 2.0 * (hl.goal() - low.start.head<3>()).norm());

    const auto high = terrain::makeBuiltinWorld("step:h=0.3", res);
    const Heuristic hh = buildHeuristic(*high.tree, high.goal, 0.0, s);
    const double w = hh.h(high.start.head<3>());
    EXPECT_FALSE(Heuristic::isUnknown(w));
    EXPECT_TRUE(std::isinf(w)) << "h = " << w;
    // The far side itself is fine.
    EXPECT_TRUE(std::isfinite(hh.h({4.0, 0.0, 0.3})));
  }
}

TEST(HeuristicWorlds, UpperLevelIsReachedThroughTheRamp) {
  // two_level: ramp from x = 2 at 20 deg up to a 1 m floor starting at x = 4.75, ground beneath.
  const auto world = terrain::makeBuiltinWorld("two_level", 0.1);
  const double slope = 20.0 * M_PI / 180.0;
  const double top_x = 2.0 + 1.0 / std::tan(slope);
  const double ramp_length = 1.0 / std::sin(slope);

  // Goal on the ground far from the ramp: the upper floor pays floor + ramp + ground.
  const Heuristic h = buildHeuristic(*world.tree, {0.0, 0.0, 0.0}, 0.0);
  const double hu = h.h({7.0, 0.0, 1.0});
  ASSERT_TRUE(std::isfinite(hu));
  const double via_ramp = (7.0 - top_x) + ramp_length + 2.0;
  EXPECT_GE(hu, via_ramp - 0.2);
  EXPECT_LE(hu, 1.5 * via_ramp);  // slope and step costs on the ramp

  // Goal on the ground right under the upper floor: 1 m below, yet the upper floor's cost is
  // the way back over the floor, down the ramp and around it under the floor again.
  const Heuristic hg = buildHeuristic(*world.tree, {7.0, 0.0, 0.0}, 0.0);
  EXPECT_LT(hg.h({7.5, 0.0, 0.0}), 0.7);  // same (lower) level: direct
  const double above = hg.h({7.0, 0.0, 1.0});
  ASSERT_TRUE(std::isfinite(above));
  EXPECT_GE(above, (7.0 - top_x) + ramp_length + (7.0 - (top_x + 0.05)) - 0.2);
}

TEST(HeuristicWorlds, EveryBuiltinWorldLeadsFromItsStartToItsGoal) {
  // Every world for the flippered robot; every one but rescue (a 0.25 m step, 0.17 m stairs)
  // for the flipper-less robot too.
  for (const bool flippers : {true, false}) {
    const TraversabilitySettings s =
        withRobotLimits({}, flippers ? test::flipperRobot() : test::flipperlessRobot());
    for (const std::string& name : terrain::builtinWorldNames()) {
      for (double res : {0.1, 0.05}) {
        SCOPED_TRACE(name + " at " + std::to_string(res) + (flippers ? "" : ", no flippers"));
        const auto world = terrain::makeBuiltinWorld(name, res);
        const Heuristic h = buildHeuristic(*world.tree, world.goal, 0.3, s);
        const Eigen::Vector3d start = world.start.head<3>();
        const double v = h.h(start);
        if (!flippers && name == "rescue") {
          EXPECT_TRUE(std::isinf(v)) << "h(start) = " << v;
          continue;
        }
        ASSERT_TRUE(std::isfinite(v)) << "h(start) = " << v;
        EXPECT_GE(v, (h.goal() - start).norm() - 0.3 - res);  // never below the straight line
      }
    }
  }
}

TEST(HeuristicWorlds, UnconnectedLevelIsUnreachable) {
  const double res = 0.1;
  octomap::OcTree tree(res);
  addGround(tree, -5.0, 5.0, -5.0, 5.0);
  fillBox(tree, {1.0, -1.5, 0.8}, {4.0, 1.5, 1.0});  // a floating floor 0.8 m above the ground
  finish(tree);
  const Heuristic h = buildHeuristic(tree, {-3.0, 0.0, 0.0}, 0.5);
  const double on_level = h.h({2.5, 0.0, 1.0});
  EXPECT_FALSE(Heuristic::isUnknown(on_level));
  EXPECT_TRUE(std::isinf(on_level));
  // The ground beneath it is still reachable (multi-level surface).
  EXPECT_TRUE(std::isfinite(h.h({2.5, 0.0, 0.0})));
  // The goal region is labelled zero.
  EXPECT_EQ(h.h({-3.0, 0.0, 0.0}), 0.0);
  EXPECT_GT(h.numSources(), 1u);
}

TEST(HeuristicWorlds, LookupFartherThanThresholdIsUnknown) {
  const auto world = terrain::makeBuiltinWorld("flat", 0.1);
  const Heuristic h = buildHeuristic(*world.tree, world.goal, 0.0);
  const double t = h.graph().settings().lookup_max_distance;
  EXPECT_TRUE(Heuristic::isUnknown(h.h({0.0, 0.0, t + 0.2})));  // above the ground
  EXPECT_TRUE(Heuristic::isUnknown(h.h({50.0, 0.0, 0.0})));     // off the map
  EXPECT_TRUE(Heuristic::isUnknown(h.h({std::nan(""), 0.0, 0.0})));
  EXPECT_TRUE(std::isfinite(h.h({0.0, 0.0, t - 0.1})));
  const std::vector<Eigen::Vector3d> batch{{0.0, 0.0, 0.0}, {50.0, 0.0, 0.0}, {1.0, 1.0, 0.0}};
  const auto values = h.h(batch);
  ASSERT_EQ(values.size(), 3u);
  EXPECT_EQ(values[0], h.h(batch[0]));
  EXPECT_TRUE(Heuristic::isUnknown(values[1]));
  EXPECT_EQ(values[2], h.h(batch[2]));
}

TEST(HeuristicWorlds, GridFastPathEqualsKdTree) {
  const auto world = terrain::makeBuiltinWorld("rubble", 0.05);
  const auto g = TraversabilityGraph::build(*world.tree);
  const uint32_t seed = 777;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-3.5, 10.5), uy(-4.5, 4.5), uz(-0.3, 0.6);
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
    for (double t : {0.05, 0.2, 0.5}) {
      const uint32_t a = g->nearestTraversable(p, t);
      const uint32_t b = g->lookup().nearest(p, t);
      ASSERT_EQ(a == VertexLookup::kNone, b == VertexLookup::kNone) << p.transpose() << " t " << t;
      if (a != VertexLookup::kNone) {
        EXPECT_NEAR((g->positions()[a].cast<double>() - p).norm(),
                    (g->positions()[b].cast<double>() - p).norm(), 1e-5);
      }
    }
  }
}

TEST(HeuristicWorlds, ConcurrentQueriesMatchSerialOnes) {
  const auto world = terrain::makeBuiltinWorld("rescue", 0.1);
  const Heuristic h = buildHeuristic(*world.tree, world.goal, 0.3);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> ux(-3.0, 10.0), uy(-4.0, 4.0), uz(-0.2, 1.0);
  std::vector<Eigen::Vector3d> points(20000);
  for (auto& p : points)
    p = {ux(rng), uy(rng), uz(rng)};
  const std::vector<double> serial = h.h(points);
  std::vector<std::vector<double>> results(4, std::vector<double>(points.size()));
  std::vector<std::thread> threads;
  for (size_t t = 0; t < results.size(); ++t) {
    threads.emplace_back([&, t] {
      for (size_t i = 0; i < points.size(); ++i)
        results[t][i] = h.h(points[(i + 977 * t) % points.size()]);
    });
  }
  for (auto& t : threads)
    t.join();
  for (size_t t = 0; t < results.size(); ++t) {
    for (size_t i = 0; i < points.size(); i += 7) {
      const double a = results[t][i], b = serial[(i + 977 * t) % points.size()];
      ASSERT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << "thread " << t << " query " << i;
    }
  }
}

TEST(HeuristicWorlds, BadInputGivesTypedErrors) {
  octomap::OcTree empty(0.1);
  EXPECT_EQ(statusOf([&] { TraversabilityGraph::build(empty); }), Status::kInvalidInput);

  const double res = 0.1;
  octomap::OcTree tree(res);
  addGround(tree, -3.0, 8.0, -3.0, 3.0);
  fillBox(tree, {4.5, -0.5, 0.0}, {5.5, 0.5, 1.5});   // a 1.5 m block
  fillBox(tree, {-1.0, 2.0, 0.0}, {-0.8, 2.2, 1.0});  // a 0.2 m pole
  finish(tree);
  const auto g = TraversabilityGraph::build(tree);
  auto status = [&](const Eigen::Vector3d& goal) {
    return statusOf([&] { Heuristic(g, goal, 0.3); });
  };
  EXPECT_EQ(status({0.0, 0.0, 0.0}), Status::kOk);
  EXPECT_EQ(status({0.0, 0.0, 2.0}), Status::kInvalidGoal);  // in the air
  EXPECT_EQ(status({5.0, 0.0, 0.5}), Status::kInvalidGoal);  // inside the block
  EXPECT_EQ(status({std::nan(""), 0.0, 0.0}), Status::kInvalidGoal);
  EXPECT_EQ(status({0.0, std::numeric_limits<double>::infinity(), 0.0}), Status::kInvalidGoal);
  EXPECT_EQ(status({40.0, 0.0, 0.0}), Status::kInvalidGoal);      // off the map
  EXPECT_EQ(status({-0.9, 2.1, 1.0}), Status::kUnreachableGoal);  // on top of the pole
  EXPECT_EQ(statusOf([&] { Heuristic(g, {0.0, 0.0, 0.0}, -1.0); }), Status::kInvalidGoal);
  // Small offsets are snapped.
  const Heuristic h(g, {0.02, 0.03, 0.2}, 0.3);
  EXPECT_LT(std::abs(h.goal().z()), 1e-6);
  try {
    Heuristic(g, {0.0, 0.0, 2.0}, 0.3);
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);  // one-line message
  }
}

TEST(HeuristicWorlds, RealScanHasFiniteCostFromOriginToFarGround) {
  const std::string path = std::string(TP_SHARED_DATA_DIR) + "/tvs_scan_0000_ds0.1.pcd";
  if (!std::ifstream(path).good()) GTEST_SKIP() << "real scan not present at " << path;
  terrain::MapLoadOptions options;
  options.resolution = 0.1;
  options.condition = true;  // as recorded its stray returns block the headings around them
  const auto tree = terrain::loadMap(path, options);
  const auto g = TraversabilityGraph::build(*tree);
  EXPECT_GT(g->numVertices(), 10000u);
  EXPECT_GT(g->numEdges(), 10000u);
  const Heuristic h(g, {10.0, -5.0, -0.3}, 0.5);
  EXPECT_LT(std::abs(h.goal().z() - (-0.3)), 0.5);
  const double v = h.h({0.0, 0.0, -0.05});
  ASSERT_TRUE(std::isfinite(v)) << "h at the origin: " << v;
  EXPECT_GE(v, (h.goal() - Eigen::Vector3d(0.0, 0.0, -0.05)).norm() - 0.5);
  std::cout << "[ INFO     ] real scan: " << g->numVertices() << " vertices, " << g->numEdges()
            << " edges, h(0,0) = " << v << ", build " << h.timings().total << " s\n";
}

}  // namespace
}  // namespace tracked_planner::traversability
