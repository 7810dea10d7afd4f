#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <ompl/base/ScopedState.h>

#include "planning_test_utils.h"
#include "propagation_fixture.h"
#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/planning/candidate_controls.h"
#include "tracked_planner/planning/contact_goal.h"
#include "tracked_planner/planning/control_layout.h"
#include "tracked_planner/planning/scenarios.h"
#include "tracked_planner/planning/tracked_planner.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::planning {
namespace {

physics::RobotConfig flipperless() {
  return physics::loadRobotConfig(std::string(TP_SOURCE_DIR) + "/config/robot_flipperless.yaml");
}

TEST(ControlLayout, DimensionsAndBoundsFollowTheRobotAndTheSetting) {
  const physics::RobotConfig robot = test::shippedRobot();
  const ControlLayout pairs(robot.vehicle, FlipperControl::kPairs);
  ASSERT_EQ(pairs.dimension(), 4u);
  const auto b = pairs.bounds();
  EXPECT_EQ(b.high[0], robot.vehicle.track.max_speed);
  EXPECT_EQ(b.low[1], -robot.vehicle.track.max_speed);
  EXPECT_EQ(b.low[2], robot.vehicle.flippers[0].lower);
  EXPECT_EQ(b.high[3], robot.vehicle.flippers[1].upper);
  const double u[] = {0.5, 0.4, 0.3, -0.2};
  EXPECT_EQ(pairs.flipperTargets(u), (std::vector<double>{0.3, 0.3, -0.2, -0.2}));

  const ControlLayout four(robot.vehicle, FlipperControl::kIndependent);
  ASSERT_EQ(four.dimension(), 6u);
  const double v[] = {0.5, 0.4, 0.1, 0.2, 0.3, 0.4};
  EXPECT_EQ(four.flipperTargets(v), (std::vector<double>{0.1, 0.2, 0.3, 0.4}));

  EXPECT_EQ(ControlLayout(robot.vehicle, FlipperControl::kFixed).dimension(), 2u);
  EXPECT_EQ(ControlLayout(flipperless().vehicle, FlipperControl::kPairs).dimension(), 2u);
}

TEST(ControlLayout, AppliesTracksAndFlipperTargetsToTheSimulation) {
  const physics::RobotConfig robot = test::shippedRobot();
  auto map = terrain::makeBuiltinWorld("flat", 0.05).tree;
  physics::Simulation sim(map, robot.vehicle, physics::ModelType::kSurface, robot.world);
  const ControlLayout four(robot.vehicle, FlipperControl::kIndependent);
  const double u[] = {0.5, -0.4, 0.1, 0.2, -0.3, 0.4};
  four.apply(u, sim);
  EXPECT_EQ(sim.trackSpeeds(), Eigen::Vector2d(0.5, -0.4));
  const std::vector<double> targets = sim.flipperTargets();
  ASSERT_EQ(targets.size(), 4u);
  for (int f = 0; f < 4; ++f)
    EXPECT_DOUBLE_EQ(targets[f], u[2 + f]) << "flipper " << f;
  EXPECT_THROW(sim.setFlipperTarget(4, 0.0), Error);
}

// Candidates stay in bounds, keep the source's command and targets as often as asked, and
// otherwise draw tracks over the whole range and flippers near the postures.
TEST(CandidateControls, KeepsOrDrawsAsConfigured) {
  const physics::RobotConfig robot = test::shippedRobot();
  auto map = terrain::makeBuiltinWorld("flat", 0.05).tree;
  physics::Simulation sim(map, robot.vehicle, physics::ModelType::kSurface, robot.world);
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  sim.setTrackSpeeds(0.7, 0.6);
  sim.setFlipperTargets(-0.4, 0.9);
  const std::vector<double> source = sim.snapshot();
  const ControlLayout layout(robot.vehicle, FlipperControl::kPairs);
  CandidateSampling sampling;
  sampling.track_keep_probability = 0.5;
  sampling.track_noise = 0.0;
  sampling.flipper_keep_probability = 0.5;
  sampling.postures = {{1.0, -1.0}};
  sampling.posture_noise = 0.05;
  const CandidateControls candidates(layout.bounds(), 2, sampling, sim.snapshotFlipperTargets());
  ompl::RNG rng(42);
  int kept_tracks = 0, kept_flippers = 0, near_posture = 0;
  const int n = 2000;
  const auto bounds = layout.bounds();
  for (int i = 0; i < n; ++i) {
    double u[4];
    candidates.draw(source.data(), u, rng);
    for (int d = 0; d < 4; ++d) {
      ASSERT_GE(u[d], bounds.low[d]);
      ASSERT_LE(u[d], bounds.high[d]);
    }
    if (u[0] == 0.7 && u[1] == 0.6) ++kept_tracks;
    if (u[2] == -0.4 && u[3] == 0.9) ++kept_flippers;
    if (std::abs(u[2] - 1.0) < 0.25 && std::abs(u[3] + 1.0) < 0.25) ++near_posture;
  }
  EXPECT_NEAR(kept_tracks, n / 2, n / 10);
  EXPECT_NEAR(kept_flippers, n / 2, n / 10);
  EXPECT_EQ(kept_flippers + near_posture, n);
}

// Outside the goal, the heuristic's h is the planners' distance (on flat ground: cost 1 per
// metre from the edge of the goal disc); distanceGoal() stays the metric distance.
TEST(ContactGoal, RanksStatesByCostToGoWhenAskedAndStillTestsTheRealRegion) {
  test::PropagationFixture f;
  auto heuristic = std::make_shared<const traversability::Heuristic>(
      traversability::TraversabilityGraph::build(*f.map, test::shippedTraversability()),
      Eigen::Vector3d(5.0, 0.0, 0.0), 0.5);
  ContactGoal goal(f.si, f.space.get(), heuristic->goal(), 0.5);
  const ompl::base::ScopedState<> start = f.start();
  double euclidean = 0.0;
  EXPECT_FALSE(goal.isSatisfied(start.get(), &euclidean));
  goal.rankByHeuristic(heuristic);
  double ranked = 0.0;
  EXPECT_FALSE(goal.isSatisfied(start.get(), &ranked));
  const double h = heuristic->h(f.space->contactPoint(start.get()));
  ASSERT_TRUE(std::isfinite(h));
  EXPECT_DOUBLE_EQ(ranked, h);
  EXPECT_NEAR(ranked, euclidean - 0.5, 0.1);
  EXPECT_DOUBLE_EQ(goal.distanceGoal(start.get()), euclidean);
}

// The planner commands the flippers: a plan with the default flippered robot and pair control
// carries commanded targets and measured angles at every state, and the targets change along
// the plan (the candidates draw postures); the flipper-less robot's plan has neither.
TEST(FlipperPlanning, PlansCarryFlipperCommandsAndAngles) {
  const terrain::BuiltinWorld world = terrain::makeBuiltinWorld("flat", 0.05);
  PlanRequest r;
  r.start = world.start;
  r.goal = Eigen::Vector3d(4.0, 0.0, 0.0);
  r.settings = test::shippedPlannerSettings();
  r.settings.seed = 3;
  r.settings.time_limit = 60.0;
  TrackedPlanner planner(world.tree, test::shippedRobot(), test::shippedTraversability());
  const PlanResult result = planner.plan(r);
  ASSERT_EQ(result.status, Status::kExactSolution) << result.message;
  EXPECT_TRUE(result.validated) << result.message;
  std::set<double> targets;
  for (const PathPoint& p : result.path) {
    ASSERT_EQ(p.flipper_targets.size(), 4u);
    ASSERT_EQ(p.flippers.size(), 4u);
    EXPECT_EQ(p.flipper_targets[0], p.flipper_targets[1]);  // pairs share a target
    EXPECT_EQ(p.flipper_targets[2], p.flipper_targets[3]);
    targets.insert(p.flipper_targets[0]);
  }
  EXPECT_GT(targets.size(), 1u) << "the flippers never moved";
  // The last state holds what was last commanded.
  const std::size_t n = result.path.size();
  ASSERT_GE(n, 2u);
  EXPECT_EQ(result.path[n - 1].flipper_targets, result.path[n - 2].flipper_targets);

  TrackedPlanner plain(world.tree, flipperless(), test::shippedTraversability());
  const PlanResult two_tracks = plain.plan(r);
  ASSERT_EQ(two_tracks.status, Status::kExactSolution) << two_tracks.message;
  for (const PathPoint& p : two_tracks.path) {
    EXPECT_TRUE(p.flipper_targets.empty());
    EXPECT_TRUE(p.flippers.empty());
  }
}

PlanResult planScenario(const LoadedScenario& sc, const physics::RobotConfig& robot,
                        std::uint32_t seed) {
  PlanRequest r;
  r.start = sc.scenario.start;
  r.goal = sc.scenario.goal;
  r.settings = test::shippedPlannerSettings();
  r.settings.seed = seed;
  r.settings.time_limit = 60.0;
  r.settings.goal_radius = sc.scenario.goal_radius;
  TrackedPlanner planner(sc.map, robot, test::shippedTraversability());
  return planner.plan(r);
}

// A builtin world from its start to its goal at 0.05 m (seed 1).
PlanResult planBuiltin(const std::string& spec, const physics::RobotConfig& robot) {
  LoadedScenario sc;
  const terrain::BuiltinWorld world = terrain::makeBuiltinWorld(spec, 0.05);
  sc.map = world.tree;
  sc.scenario.start = world.start;
  sc.scenario.goal = world.goal;
  return planScenario(sc, robot, 1);
}

// Issue 17's acceptance: the flippered robot plans up and down the standard stairs, onto the
// 0.25 m step and across the 0.3 m gap, exactly and validated, within the time limit (seed 1;
// make bench-planner runs 20 seeds of each).
TEST(FlipperPlanning, StandardStairsUpAndDownAStepAndAGapAreSolvedAndValidated) {
  for (const char* name : {"stairs-up", "stairs-down", "step-25cm", "gap-30cm"}) {
    const LoadedScenario sc = loadScenario(name);
    const PlanResult result = planScenario(sc, test::shippedRobot(), 1);
    ASSERT_EQ(result.status, Status::kExactSolution) << name << ": " << result.message;
    EXPECT_TRUE(result.validated) << name << ": " << result.message;
    EXPECT_LE(result.validation_goal_distance_m, sc.scenario.goal_radius) << name;
  }
}

// What the graph bridges the robot drives across: a 0.5 m gap, the widest its max_gap spans at
// 0.05 m voxels, is planned, exactly and validated.
TEST(FlipperPlanning, TheWidestGapTheGraphBridgesIsCrossed) {
  const PlanResult result = planBuiltin("gap:w=0.5", test::shippedRobot());
  ASSERT_EQ(result.status, Status::kExactSolution) << result.message;
  EXPECT_TRUE(result.validated) << result.message;
}

// The flipper-less robot keeps planning what it planned before.
TEST(FlipperPlanning, TheFlipperlessRobotStillPlansALowStep) {
  const PlanResult result = planBuiltin("step:h=0.10", flipperless());
  ASSERT_EQ(result.status, Status::kExactSolution) << result.message;
  EXPECT_TRUE(result.validated) << result.message;
}

}  // namespace
}  // namespace tracked_planner::planning
