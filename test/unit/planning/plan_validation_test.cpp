#include <gtest/gtest.h>

#include <cmath>

#include "planning_test_utils.h"
#include "tracked_planner/planning/physics_propagator.h"
#include "tracked_planner/planning/plan_validation.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::planning {
namespace {

std::shared_ptr<const octomap::OcTree> world(const std::string& spec) {
  return terrain::makeBuiltinWorld(spec, 0.05).tree;
}

std::vector<PathPoint> straight(double speed, double seconds) {
  std::vector<PathPoint> path(2);
  path[0].left = path[0].right = speed;
  path[0].duration = seconds;
  path[1].t = seconds;
  return path;
}

// Heading +y from the origin towards the edge of a 4 m wide flat world (y = 2 m).
const Eigen::Vector4d kStartToEdge(0.0, 0.0, 0.0, M_PI / 2.0);
const Eigen::Vector3d kGoalBeyondEdge(0.0, 8.0, 0.0);

TEST(PlanValidation, AHealthyReplayReachesItsGoalWithNoFailure) {
  const auto map = world("flat");
  const physics::RobotConfig robot = test::shippedRobot();
  const auto path = straight(0.5, 2.0);
  const Eigen::Vector4d start(0.0, 0.0, 0.0, 0.0);
  const ValidationResult far = validatePlan(map, robot, physics::ModelType::kSurface, start, path,
                                            Eigen::Vector3d(5.0, 0.0, 0.0), 0.5, 0.1);
  EXPECT_TRUE(far.failure.empty()) << far.failure;
  EXPECT_FALSE(far.reached);
  EXPECT_EQ(far.trajectory.size(), 21u);  // the start and every 0.1 s
  // The re-simulation is deterministic: aimed at where it ends, it is reached.
  const ValidationResult v = validatePlan(map, robot, physics::ModelType::kSurface, start, path,
                                          far.final_contact, 0.01, 0.1);
  EXPECT_TRUE(v.failure.empty()) << v.failure;
  EXPECT_TRUE(v.reached);
  EXPECT_GT(v.final_contact.x(), 0.8);
}

// The planner's own validity stops the replay at the edge: it never reports a fall.
TEST(PlanValidation, DrivingOffTheMapStopsAtTheFirstUnhealthyStepWithAReason) {
  const auto map = world("flat:ymin=-2,ymax=2");
  const physics::RobotConfig robot = test::shippedRobot();
  const ValidationResult v =
      validatePlan(map, robot, physics::ModelType::kSurface, kStartToEdge, straight(1.0, 10.0),
                   kGoalBeyondEdge, 0.5, 0.1, validationChecksFor(test::shippedPlannerSettings()));
  std::printf("off the edge: stopped at t = %.2f s: %s (chassis at y %.2f, z %.2f)\n",
              v.failure_time_s, v.failure.c_str(), v.trajectory.back().translation().y(),
              v.trajectory.back().translation().z());
  ASSERT_FALSE(v.failure.empty());
  EXPECT_FALSE(v.reached);
  EXPECT_GT(v.failure_time_s, 1.0);                        // it drove to the edge first
  EXPECT_LT(v.failure_time_s, 6.0);                        // the edge is 2 m away at 1 m/s
  EXPECT_GT(v.trajectory.back().translation().z(), -1.5);  // stopped, not fallen for seconds
}

// A body faster than HealthLimits' bound ("exploding") stops the replay at that step. The
// bound is set below the commanded track speed, so the drive itself trips it.
TEST(PlanValidation, AnExplodingStateStopsTheReplay) {
  const auto map = world("flat");
  const physics::RobotConfig robot = test::shippedRobot();
  ValidationChecks checks;
  checks.health.max_linear_speed = 0.5;  // m/s; the drive ramps to 1 m/s at max_acceleration
  const ValidationResult v =
      validatePlan(map, robot, physics::ModelType::kSurface, Eigen::Vector4d::Zero(),
                   straight(1.0, 5.0), Eigen::Vector3d(5.0, 0.0, 0.0), 0.5, 0.1, checks);
  ASSERT_EQ(v.failure.rfind("the simulation exploded", 0), 0u) << v.failure;
  EXPECT_FALSE(v.reached);
  EXPECT_GT(v.failure_time_s, 0.0);
  EXPECT_LT(v.failure_time_s, 2.0);                       // as soon as the chassis passes 0.5 m/s
  EXPECT_LT(v.trajectory.back().translation().x(), 1.0);  // stopped early, not after 5 s
}

// The chain's constraint errors are part of its health (the surface model has none).
TEST(PlanValidation, ChainConstraintErrorsOverTheirBoundStopTheReplay) {
  const auto map = world("flat");
  const physics::RobotConfig robot = test::shippedRobot();
  const Eigen::Vector4d start(0.0, 0.0, 0.0, 0.0);
  ValidationChecks checks;
  checks.health.max_hinge_error = 1e-5;  // far below what the PGS solve leaves (about a millimetre)
  const ValidationResult v =
      validatePlan(map, robot, physics::ModelType::kChain, start, straight(0.5, 1.0),
                   Eigen::Vector3d(0.5, 0.0, 0.0), 0.5, 0.1, checks);
  ASSERT_EQ(v.failure.rfind("a chain hinge opened by", 0), 0u) << v.failure;
  EXPECT_FALSE(v.reached);
  EXPECT_LE(v.failure_time_s, 0.011);  // the first step already
  const ValidationResult surface =
      validatePlan(map, robot, physics::ModelType::kSurface, start, straight(0.5, 1.0),
                   Eigen::Vector3d(0.5, 0.0, 0.0), 0.5, 0.1, checks);
  EXPECT_TRUE(surface.failure.empty()) << surface.failure;
}

// The planner's propagator flags the same constraint bounds (HealthLimits), so a chain plan is
// never built through states its validation would refuse.
TEST(PlanValidation, ThePlannerFlagsTheSameChainConstraintBounds) {
  const physics::RobotConfig robot = test::shippedRobot();
  physics::Simulation sim(world("flat"), robot.vehicle, physics::ModelType::kChain, robot.world);
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(PhysicsPropagator::flagsOf(sim, physics::HealthLimits()) & kFlagConstraint, 0u);
  physics::HealthLimits tight;
  tight.max_hinge_error = 1e-5;
  EXPECT_NE(PhysicsPropagator::flagsOf(sim, tight) & kFlagConstraint, 0u);
  ValidationChecks checks;
  checks.health = tight;
  EXPECT_EQ(unhealthyReason(sim, checks, chassisBounds(*world("flat"), 0.5))
                .rfind("a chain hinge opened by", 0),
            0u);
}

// Roll, pitch and the map bounds are the validity checker's, which the planner applies to the
// state ending each propagation step; between two such states the replay must not judge them,
// or it refuses plans whose replay is the planned motion itself.
TEST(PlanValidation, AttitudeIsCheckedOnlyWhereThePlannerChecksIt) {
  const physics::RobotConfig robot = test::shippedRobot();
  physics::Simulation sim(world("flat"), robot.vehicle, physics::ModelType::kSurface, robot.world);
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  ValidationChecks checks;
  checks.limits.max_roll = 10.0;
  checks.limits.max_pitch = -1.0;  // any pitch is over it
  const Eigen::AlignedBox3d bounds = chassisBounds(*world("flat"), 0.5);
  EXPECT_EQ(unhealthyReason(sim, checks, bounds, true), "the robot pitches over the limit");
  EXPECT_EQ(unhealthyReason(sim, checks, bounds, false), "");
}

}  // namespace
}  // namespace tracked_planner::planning
