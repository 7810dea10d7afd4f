// The graph with each shipped robot's limits (issue 17): steps, stair flights and gaps the
// flippered robot climbs are edges with effort costs; the flipper-less robot's are not.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "test_robots.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/traversability/heuristic.h"

namespace tracked_planner::traversability {
namespace {

using test::flipperlessRobot;
using test::flipperRobot;

const char* const kStairs = "stairs:n=5,rise=0.17,run=0.28";  // landing 0.85 m up from 3.12 m

struct Query {
  double h_start;
  std::vector<double> along;  // h at x = 1, 2, ..., 5 m on y = 0 (the ground contact)
};

// h from the world's start to `goal` (the world's own when absent) and along the route.
Query query(const std::string& spec, const RobotLimits& limits,
            const Eigen::Vector3d* start = nullptr, const Eigen::Vector3d* goal = nullptr) {
  const terrain::BuiltinWorld world = terrain::makeBuiltinWorld(spec, 0.05);
  const TraversabilitySettings s = withRobotLimits({}, limits);
  const Heuristic h = buildHeuristic(*world.tree, goal ? *goal : world.goal, 0.3, s);
  Query q;
  q.h_start = h.h(start ? *start : Eigen::Vector3d(world.start.head<3>()));
  for (double x = 1.0; x <= 5.0; x += 1.0) {
    // The surface's height at x: the highest vertex near (x, 0).
    double z = -1e9;
    for (const auto& p : h.graph().positions()) {
      if (std::abs(p.x() - x) < 0.03 && std::abs(p.y()) < 0.03) z = std::max(z, double(p.z()));
    }
    q.along.push_back(h.h(Eigen::Vector3d(x, 0.0, z)));
  }
  return q;
}

TEST(RobotLimits, FlipperRobotClimbsTheStandardFlight) {
  const Query up = query(kStairs, flipperRobot());
  ASSERT_TRUE(std::isfinite(up.h_start)) << "h = " << up.h_start;
  // Over the flight, not around it: h falls along the route to the landing.
  for (size_t i = 1; i < up.along.size(); ++i) {
    ASSERT_TRUE(std::isfinite(up.along[i])) << "x = " << i + 1;
    EXPECT_LT(up.along[i], up.along[i - 1]) << "x = " << i + 1;
  }
  // Down from the landing to the foot of the flight.
  const Eigen::Vector3d landing(4.0, 0.0, 0.85), foot(0.5, 0.0, 0.0);
  const Query down = query(kStairs, flipperRobot(), &landing, &foot);
  EXPECT_TRUE(std::isfinite(down.h_start)) << "h = " << down.h_start;
  EXPECT_LT(down.along[0], down.along[2]);  // x = 1 m is nearer the goal than x = 3 m
}

TEST(RobotLimits, FlipperRobotClimbsAQuarterMetreStepAndCrossesAGap) {
  for (const char* spec : {"step:h=0.25", "gap:w=0.3", "gap:w=0.5"}) {
    const Query q = query(spec, flipperRobot());
    ASSERT_TRUE(std::isfinite(q.h_start)) << spec;
    for (size_t i = 1; i < q.along.size(); ++i)
      EXPECT_LT(q.along[i], q.along[i - 1]) << spec << " x = " << i + 1;
  }
  // Not a half-metre step, nor a gap the robot crosses only with its flippers raised (max_gap
  // 0.55 m: a 0.5 m gap at 0.05 m voxels).
  EXPECT_TRUE(std::isinf(query("step:h=0.5", flipperRobot()).h_start));
  EXPECT_TRUE(std::isinf(query("gap:w=0.6", flipperRobot()).h_start));
}

TEST(RobotLimits, EffortGrowsWithStepHeightAndFlightSlope) {
  // From a one-voxel step (flat snaps its goal to another column: 5 cm farther).
  double previous = query("step:h=0.05", flipperRobot()).h_start;
  for (double h : {0.1, 0.15, 0.2, 0.25}) {
    const double v = query("step:h=" + std::to_string(h), flipperRobot()).h_start;
    ASSERT_TRUE(std::isfinite(v)) << "step " << h;
    EXPECT_GT(v, previous + 0.05) << "step " << h;
    previous = v;
  }
  // Flights of one run with higher risers: steeper costs more.
  previous = query("flat", flipperRobot()).h_start;
  for (double rise : {0.08, 0.12, 0.17}) {
    const double v =
        query("stairs:n=5,run=0.28,rise=" + std::to_string(rise), flipperRobot()).h_start;
    ASSERT_TRUE(std::isfinite(v)) << "rise " << rise;
    EXPECT_GT(v, previous + 0.05) << "rise " << rise;
    previous = v;
  }
}

TEST(RobotLimits, FlipperlessRobotKeepsItsLimits) {
  // What it did before the limits moved to the robot config: these pass ...
  for (const char* spec : {"step:h=0.1", "step:h=0.15", "stairs", "gap:w=0.3", "ramp"}) {
    EXPECT_TRUE(std::isfinite(query(spec, flipperlessRobot()).h_start)) << spec;
  }
  // ... and the standard flight and the quarter-metre step do not.
  EXPECT_TRUE(std::isinf(query(kStairs, flipperlessRobot()).h_start));
  EXPECT_TRUE(std::isinf(query("step:h=0.25", flipperlessRobot()).h_start));
}

TEST(RobotLimits, StairsSlopeBlocksFlightsNotRamps) {
  // A 30 degree ramp is smooth: max_stairs_slope_deg does not apply to it.
  RobotLimits l = flipperlessRobot();
  EXPECT_TRUE(std::isfinite(query("ramp:angle=30,length=2", l).h_start));
  // The same limit on smooth ground blocks the ramp.
  l.max_slope_deg = l.max_stairs_slope_deg;
  EXPECT_TRUE(std::isinf(query("ramp:angle=30,length=2", l).h_start));
}

TEST(RobotLimits, ComeFromTheRobotNotTheHeuristicFile) {
  const TraversabilitySettings s = withRobotLimits({}, flipperRobot());
  EXPECT_EQ(s.max_step, 0.25);
  EXPECT_EQ(s.footprint_width, 0.62);
  EXPECT_EQ(robotLimits(s).min_clearance, flipperRobot().min_clearance);
  for (const char* key : {"max_step", "max_slope_deg", "max_stairs_slope_deg", "min_clearance",
                          "footprint_length", "footprint_width", "underbody_clearance",
                          "underbody_radius", "underbody_length", "underbody_width"}) {
    try {
      traversabilitySettingsFromYaml(YAML::Load(std::string(key) + ": 0.3"));
      ADD_FAILURE() << key << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::kInvalidInput);
      EXPECT_NE(std::string(e.what()).find("robot limit"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::string("limits.") + key), std::string::npos)
          << e.what();
    }
  }
  RobotLimits bad = flipperRobot();
  bad.max_step = 0.4;  // not below the clearance
  EXPECT_THROW(withRobotLimits({}, bad), Error);
  bad = flipperRobot();
  bad.max_stairs_slope_deg = 45.0;  // steeper than smooth ground
  EXPECT_THROW(withRobotLimits({}, bad), Error);
}

}  // namespace
}  // namespace tracked_planner::traversability
