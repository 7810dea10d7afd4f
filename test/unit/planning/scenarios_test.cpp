// The shared scenario suite (tests and `bench --scenarios`): every scenario is a problem the
// default robot can start and whose goal its graph reaches.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "planning_test_utils.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/simulation.h"
#include "tracked_planner/planning/scenarios.h"
#include "tracked_planner/terrain/surface_placement.h"
#include "tracked_planner/traversability/heuristic.h"

namespace tracked_planner::planning {
namespace {

TEST(Scenarios, EveryStartIsValidAndItsGoalReachableForTheDefaultRobot) {
  const physics::RobotConfig robot = test::shippedRobot();
  const auto settings = test::shippedTraversability();
  const auto names = scenarioNames();
  ASSERT_EQ(names.size(), 17u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const LoadedScenario sc = loadScenario(name);
    const Scenario& s = sc.scenario;
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.map.rfind("scan:", 0) == 0, name.find("-scanned") != std::string::npos);
    // As the planner does: onto the surface nearest the start's z (a scan's floor lies a
    // voxel off the clean world's), then settled there.
    terrain::PlacementOptions placement;
    placement.tolerance = settings.start_snap_tolerance;
    placement.max_step = settings.max_step;
    placement.clearance = settings.min_clearance;
    Eigen::Vector3d start = s.start.head<3>();
    ASSERT_NO_THROW(start = terrain::placeOnSurface(*sc.map, start, placement).position);
    physics::Simulation sim(sc.map, robot.vehicle, physics::ModelType::kSurface, robot.world);
    ASSERT_NO_THROW(sim.placeRobot(start.x(), start.y(), start.z(), s.start[3]));
    const physics::Health health = sim.health();
    EXPECT_TRUE(health.stable());
    EXPECT_FALSE(health.chassis_contact);
    const traversability::Heuristic h(traversability::TraversabilityGraph::build(*sc.map, settings),
                                      s.goal, s.goal_radius);
    const double v = h.h(start);
    EXPECT_TRUE(std::isfinite(v)) << "h at the start = " << v;
    // The route is no shortcut: at least the straight line to the goal's radius.
    EXPECT_GE(v, (s.goal - start).head<2>().norm() - s.goal_radius - 0.1);
  }
}

TEST(Scenarios, TheOriginalNamesStayAndUnknownOnesAreTypedErrors) {
  const auto names = scenarioNames();
  for (const char* n : {"flat-far", "step", "stairs", "ramp-to-platform", "rubble", "two-level"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  // stairs-down runs the flight of stairs-up the other way.
  const LoadedScenario up = loadScenario("stairs-up"), down = loadScenario("stairs-down");
  EXPECT_NEAR(down.scenario.start[0], up.scenario.goal.x(), 1e-9);
  EXPECT_NEAR(down.scenario.start[2], up.scenario.goal.z(), 1e-9);
  EXPECT_NEAR(std::abs(down.scenario.start[3]), M_PI, 1e-9);
  EXPECT_NEAR(down.scenario.goal.x(), up.scenario.start[0], 1e-9);
  for (const char* bad : {"nope", "step-scanned", "-scanned", "stairs-up-scanned-scanned"}) {
    try {
      loadScenario(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::kInvalidInput) << bad;
      EXPECT_NE(std::string(e.what()).find("stairs-up-scanned"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tracked_planner::planning
