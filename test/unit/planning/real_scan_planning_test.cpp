#include <gtest/gtest.h>

#include <fstream>

#include "planning_test_utils.h"
#include "tracked_planner/planning/real_scan_scenarios.h"
#include "tracked_planner/planning/tracked_planner.h"

namespace tracked_planner::planning {
namespace {

const std::string kScan = std::string(TP_SHARED_DATA_DIR) + "/" + kRealScanFile;

// Issue 15's acceptance on the real scan (0.1 m voxels, conditioned): exact, validated plans
// with the heuristic from open ground to open ground, the start placed on the scanned surface.
// The bench (make bench-planner) runs these pairs over 20 seeds beside OMPL's sampler.
TEST(RealScanPlanning, PairsOnOpenGroundAreSolvedAndValidated) {
  if (!std::ifstream(kScan).good()) GTEST_SKIP() << "no real scan at " << kScan;
  for (const char* name : {"real-scan", "real-scan-back"}) {
    const LoadedScenario sc = loadRealScanScenario(name, kScan);
    PlanRequest r;
    r.start = sc.scenario.start;
    r.goal = sc.scenario.goal;
    r.settings = test::shippedPlannerSettings();
    r.settings.seed = 1;
    r.settings.time_limit = 60.0;
    r.settings.goal_radius = sc.scenario.goal_radius;
    TrackedPlanner planner(sc.map, test::shippedRobot(), test::shippedTraversability());
    const PlanResult result = planner.plan(r);
    ASSERT_EQ(result.status, Status::kExactSolution) << name << ": " << result.message;
    EXPECT_TRUE(result.validated) << name << ": " << result.message;
    EXPECT_LE(result.validation_goal_distance_m, sc.scenario.goal_radius) << name;
    ASSERT_TRUE(result.start.has_value()) << name;
    EXPECT_NEAR((*result.start)[2], sc.scenario.start[2], 0.3) << name << ": placed start";
    std::cout << name << ": " << result.planning_time_s << " s, " << result.propagations
              << " propagations" << std::endl;
  }
}

TEST(RealScanPlanning, UnknownPairsAndAMissingScanAreTypedErrors) {
  EXPECT_FALSE(isRealScanScenario("real-scan-nowhere"));
  EXPECT_THROW(loadRealScanScenario("real-scan-nowhere", kScan), Error);
  EXPECT_THROW(loadRealScanScenario("real-scan", "/nonexistent/scan.pcd"), Error);
  EXPECT_EQ(realScanScenarioNames().size(), 4u);
}

}  // namespace
}  // namespace tracked_planner::planning
