#include <gtest/gtest.h>

#include <limits>

#include "planning_test_utils.h"
#include "tracked_planner/planning/contact_goal.h"
#include "tracked_planner/planning/scenarios.h"
#include "tracked_planner/planning/tracked_planner.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::planning {
namespace {

PlanRequest requestFor(const Scenario& s, std::uint32_t seed) {
  PlanRequest r;
  r.start = s.start;
  r.goal = s.goal;
  r.settings = test::shippedPlannerSettings();
  r.settings.planner = "kpiece";
  r.settings.controls_per_step = 8;
  r.settings.time_limit = 60.0;
  r.settings.seed = seed;
  r.settings.goal_radius = s.goal_radius;
  return r;
}

void expectSolved(const std::string& name) {
  const LoadedScenario sc = loadScenario(name);
  TrackedPlanner planner(sc.map, test::shippedRobot(), test::shippedTraversability());
  const std::uint32_t seed = 7;
  const PlanResult a = planner.plan(requestFor(sc.scenario, seed));
  ASSERT_EQ(a.status, Status::kExactSolution) << name << " seed " << seed << ": " << a.message;
  EXPECT_TRUE(a.validated) << name << ": re-simulation ends " << a.validation_goal_distance_m
                           << " m from the goal";
  EXPECT_LE(a.validation_goal_distance_m, sc.scenario.goal_radius);
  ASSERT_GE(a.path.size(), 2u);
  EXPECT_LT((a.path.front().pose.translation() - a.trajectory.front().translation()).norm(), 1e-9);
  // Same seed, same plan.
  const PlanResult b = planner.plan(requestFor(sc.scenario, seed));
  ASSERT_EQ(b.status, Status::kExactSolution) << name;
  ASSERT_EQ(a.path.size(), b.path.size()) << name;
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].left, b.path[i].left) << name << " state " << i;
    EXPECT_EQ(a.path[i].right, b.path[i].right) << name << " state " << i;
    EXPECT_EQ(a.path[i].duration, b.path[i].duration) << name << " state " << i;
    EXPECT_TRUE(a.path[i].pose.isApprox(b.path[i].pose, 0.0)) << name << " state " << i;
  }
}

TEST(TrackedPlanner, FlatFarIsSolvedValidatedAndDeterministic) {
  expectSolved("flat-far");
}

TEST(TrackedPlanner, StepIsSolvedValidatedAndDeterministic) {
  expectSolved("step");
}

TEST(TrackedPlanner, PlacesTheStartOnTheNearestSurfaceAndReportsIt) {
  // step: ground z = 0 before x = 2 m, the step's top (0.15 m) after it.
  const LoadedScenario sc = loadScenario("step");
  TrackedPlanner planner(sc.map, test::shippedRobot(), test::shippedTraversability());
  for (const double z : {-0.2, 0.2}) {
    PlanRequest r = requestFor(sc.scenario, 1);
    r.start = Eigen::Vector4d(0.0, 0.0, z, 0.0);
    r.settings.time_limit = 2.0;
    const PlanResult result = planner.plan(r);
    ASSERT_TRUE(result.start.has_value()) << z << ": " << result.message;
    EXPECT_NEAR((*result.start)[2], 0.0, 1e-9) << z;
    EXPECT_NE(result.status, Status::kInvalidStart) << z << ": " << result.message;
  }
  PlanRequest r = requestFor(sc.scenario, 1);
  r.start = Eigen::Vector4d(3.0, 0.0, 0.3, 0.0);
  r.settings.time_limit = 2.0;
  const PlanResult on_step = planner.plan(r);
  ASSERT_TRUE(on_step.start.has_value()) << on_step.message;
  EXPECT_NEAR((*on_step.start)[2], 0.15, 1e-9);
}

class BadRequests : public ::testing::Test {
 protected:
  LoadedScenario sc = loadScenario("step");
  TrackedPlanner planner{sc.map, test::shippedRobot(), test::shippedTraversability()};

  PlanResult planWith(void (*mutate)(PlanRequest&)) {
    PlanRequest r = requestFor(sc.scenario, 1);
    r.settings.time_limit = 5.0;
    mutate(r);
    return planner.plan(r);
  }
};

TEST_F(BadRequests, EachGetsItsTypedStatusAndAMessage) {
  struct Case {
    const char* what;
    void (*mutate)(PlanRequest&);
    Status expected;
  };
  const Case cases[] = {
      {"unknown planner", [](PlanRequest& r) { r.settings.planner = "astar"; },
       Status::kInvalidInput},
      {"k = 0", [](PlanRequest& r) { r.settings.controls_per_step = 0; }, Status::kInvalidInput},
      {"time limit 0", [](PlanRequest& r) { r.settings.time_limit = 0.0; }, Status::kInvalidInput},
      {"NaN goal", [](PlanRequest& r) { r.goal.x() = std::nan(""); }, Status::kInvalidGoal},
      {"NaN goal yaw", [](PlanRequest& r) { r.goal_yaw = std::nan(""); }, Status::kInvalidGoal},
      {"goal yaw tolerance 0", [](PlanRequest& r) { r.settings.goal_yaw_tolerance_deg = 0.0; },
       Status::kInvalidInput},
      {"NaN start", [](PlanRequest& r) { r.start.y() = std::nan(""); }, Status::kInvalidStart},
      {"goal in the air", [](PlanRequest& r) { r.goal = Eigen::Vector3d(5.0, 0.0, 3.0); },
       Status::kInvalidGoal},
      {"goal off the map", [](PlanRequest& r) { r.goal = Eigen::Vector3d(50.0, 0.0, 0.0); },
       Status::kInvalidGoal},
      {"start inside the step",
       [](PlanRequest& r) { r.start = Eigen::Vector4d(3.0, 0.0, -0.25, 0.0); },
       Status::kInvalidStart},
      {"start off the map", [](PlanRequest& r) { r.start = Eigen::Vector4d(40.0, 0.0, 0.0, 0.0); },
       Status::kInvalidStart},
  };
  for (const auto& c : cases) {
    const PlanResult r = planWith(c.mutate);
    EXPECT_EQ(toString(r.status), toString(c.expected)) << c.what << ": " << r.message;
    EXPECT_FALSE(r.message.empty()) << c.what;
    EXPECT_TRUE(r.path.empty()) << c.what;
  }
}

TEST(TrackedPlanner, AGoalHeadingIsReachedAndValidated) {
  // 3 m ahead on flat ground, arriving sideways: the position alone is reached by driving
  // straight, the heading needs a turn. Asked facing +y and facing -y with the same seed: a
  // planner ignoring the heading would return one path for both, which cannot end within the
  // tolerance of both.
  auto world = terrain::makeBuiltinWorld("flat", 0.05);
  TrackedPlanner planner(world.tree, test::shippedRobot(), test::shippedTraversability());
  for (const double yaw : {M_PI / 2, -M_PI / 2}) {
    PlanRequest r;
    r.goal = Eigen::Vector3d(3.0, 0.0, 0.0);
    r.goal_yaw = yaw;
    r.settings = test::shippedPlannerSettings();
    r.settings.time_limit = 60.0;
    r.settings.seed = 3;
    const PlanResult result = planner.plan(r);
    ASSERT_EQ(toString(result.status), "exact_solution") << yaw << ": " << result.message;
    EXPECT_TRUE(result.validated) << yaw << ": " << result.message;
    const double tolerance = r.settings.goal_yaw_tolerance_deg * M_PI / 180.0;
    EXPECT_LE(headingError(result.path.back().pose, yaw), tolerance) << yaw;
    EXPECT_LE(headingError(result.trajectory.back(), yaw), tolerance) << yaw;
    EXPECT_LE(result.validation_goal_distance_m, r.settings.goal_radius) << yaw;
    ASSERT_TRUE(result.goal_yaw.has_value());
    EXPECT_EQ(*result.goal_yaw, yaw);
  }
}

TEST(TrackedPlanner, IsolatedGoalIsUnreachableAndAGoalInsideItInvalid) {
  // A 1 m high, 2 x 2 m block: its top is a surface, but no edge leads up to it.
  auto world = terrain::makeBuiltinWorld("flat", 0.05);
  for (double x = 4.025; x < 6.0; x += 0.05) {
    for (double y = -0.975; y < 1.0; y += 0.05) {
      for (double z = 0.025; z < 1.0; z += 0.05)
        world.tree->updateNode(x, y, z, true);
    }
  }
  TrackedPlanner planner(world.tree, test::shippedRobot(), test::shippedTraversability());
  PlanRequest r;
  r.goal = Eigen::Vector3d(5.0, 0.0, 1.0);
  r.settings = test::shippedPlannerSettings();
  const PlanResult result = planner.plan(r);
  EXPECT_EQ(toString(result.status), "unreachable_goal") << result.message;
  // Deep inside the block is inside an obstacle.
  r.goal = Eigen::Vector3d(5.0, 0.0, 0.3);
  const PlanResult inside = planner.plan(r);
  EXPECT_EQ(toString(inside.status), "invalid_goal") << inside.message;
}

}  // namespace
}  // namespace tracked_planner::planning
