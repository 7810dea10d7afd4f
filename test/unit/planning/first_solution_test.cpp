#include <gtest/gtest.h>

#include <cstdio>

#include "planning_test_utils.h"
#include "tracked_planner/planning/tracked_planner.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::planning {
namespace {

PlanRequest sstOnFlat(double time_limit, bool stop_at_first) {
  const terrain::BuiltinWorld w = terrain::makeBuiltinWorld("flat", 0.05);
  PlanRequest r;
  r.start = w.start;
  r.goal = w.goal;
  r.settings = test::shippedPlannerSettings();
  r.settings.planner = "sst";
  r.settings.time_limit = time_limit;
  r.settings.seed = 3;
  r.settings.stop_at_first_solution = stop_at_first;
  return r;
}

TEST(FirstSolution, ShippedSettingsStopAtTheFirstExactSolution) {
  EXPECT_TRUE(test::shippedPlannerSettings().stop_at_first_solution);
  EXPECT_TRUE(PlannerSettings().stop_at_first_solution);
}

// SST keeps improving a solution until its termination condition: by default the search ends
// at the first exact solution, far inside the time limit.
TEST(FirstSolution, SstReturnsItsFirstExactSolutionWellBeforeTheTimeLimit) {
  TrackedPlanner planner(terrain::makeBuiltinWorld("flat", 0.05).tree, test::shippedRobot(),
                         test::shippedTraversability());
  const PlanResult r = planner.plan(sstOnFlat(60.0, true));
  std::printf("sst on flat, first solution: %.2f s, %zu propagations, %zu states\n",
              r.planning_time_s, r.propagations, r.tree_states);
  ASSERT_EQ(r.status, Status::kExactSolution) << r.message;
  EXPECT_LT(r.planning_time_s, 20.0);
  EXPECT_TRUE(r.validated) << r.message;
}

// Asked to keep optimising, SST uses the whole time limit and still returns an exact solution.
TEST(FirstSolution, SstKeepsOptimisingUntilTheTimeLimitWhenAsked) {
  TrackedPlanner planner(terrain::makeBuiltinWorld("flat", 0.05).tree, test::shippedRobot(),
                         test::shippedTraversability());
  const PlanResult first = planner.plan(sstOnFlat(60.0, true));
  ASSERT_EQ(first.status, Status::kExactSolution) << first.message;
  const double limit = first.planning_time_s + 2.0;
  const PlanResult r = planner.plan(sstOnFlat(limit, false));
  ASSERT_EQ(r.status, Status::kExactSolution) << r.message;
  EXPECT_GE(r.planning_time_s, limit - 0.05);
  EXPECT_GT(r.propagations, first.propagations);
}

}  // namespace
}  // namespace tracked_planner::planning
