// The ROS layer's planned-motion conversions on hand-built plans and the shipped URDFs, without
// a master: joints from the URDF, sampling, joint states, the response's flipper fields and the
// posed robot markers.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include <ros/time.h>

#include "tracked_planner/common/status.h"
#include "tracked_planner/ros/planned_motion.h"
#include "tracked_planner/ros/robot_visuals.h"

namespace tracked_planner::ros_layer {
namespace {

std::string readUrdf(const std::string& name) {
  std::ifstream in(std::string(TP_SOURCE_DIR) + "/urdf/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

planning::PathPoint state(double t, double x, double duration, std::vector<double> targets,
                          std::vector<double> measured) {
  planning::PathPoint p;
  p.t = t;
  p.pose.translation() = Eigen::Vector3d(x, 0.0, 0.12);
  p.duration = duration;
  p.flipper_targets = std::move(targets);
  p.flippers = std::move(measured);
  return p;
}

// Three states 0, 1.5, 3.5 s; the front flippers go down, the rear ones up.
planning::PlanResult plan() {
  planning::PlanResult r;
  r.status = Status::kExactSolution;
  r.path = {state(0.0, 0.0, 1.5, {0.2, 0.2, 0.3, 0.3}, {0.6, 0.6, 0.3, 0.3}),
            state(1.5, 0.6, 2.0, {-0.4, -0.2, 0.9, 0.9}, {0.2, 0.2, 0.3, 0.3}),
            state(3.5, 1.4, 0.0, {-0.4, -0.2, 0.9, 0.9}, {-0.4, -0.2, 0.9, 0.8})};
  return r;
}

class PlannedMotion : public ::testing::Test {
 protected:
  void SetUp() override { ros::Time::init(); }
};

TEST_F(PlannedMotion, JointsComeFromTheUrdfInFlipperOrder) {
  const RobotJoints j = robotJointsFromUrdf(readUrdf("tracked_robot.urdf"));
  EXPECT_EQ(j.flippers,
            (std::vector<std::string>{"front_left_flipper_joint", "front_right_flipper_joint",
                                      "rear_left_flipper_joint", "rear_right_flipper_joint"}));
  EXPECT_EQ(j.others.size(), 6U);  // the wheels
  EXPECT_EQ(defaultRobotJoints(true).flippers, j.flippers);
  const RobotJoints none = robotJointsFromUrdf(readUrdf("tracked_robot_flipperless.urdf"));
  EXPECT_TRUE(none.flippers.empty());
  EXPECT_EQ(none.others.size(), 6U);
  EXPECT_THROW(robotJointsFromUrdf("<robot"), Error);
}

TEST_F(PlannedMotion, SamplesInterpolateStatesAndEndAtThePathsEnd) {
  const auto samples = sampleMotion(plan(), 0.25);
  ASSERT_EQ(samples.size(), 15U);  // 0, 0.25, ..., 3.25, then 3.5
  EXPECT_DOUBLE_EQ(samples.back().t, 3.5);
  EXPECT_EQ(samples.back().flippers, plan().path.back().flippers);
  const auto& mid = samples[3];  // t = 0.75, halfway through the first control
  EXPECT_DOUBLE_EQ(mid.t, 0.75);
  EXPECT_NEAR(mid.flippers[0], 0.4, 1e-12);
  EXPECT_NEAR(mid.flippers[2], 0.3, 1e-12);
  EXPECT_NEAR(mid.pose.translation().x(), 0.3, 1e-12);
  // The states' own times with dt <= 0.
  EXPECT_EQ(sampleMotion(plan(), 0.0).size(), 3U);
  EXPECT_TRUE(sampleMotion(planning::PlanResult{}, 0.1).empty());
}

TEST_F(PlannedMotion, ValidatedPlansFollowTheReSimulation) {
  auto r = plan();
  r.validated = true;
  r.settings.propagation_step = 0.1;
  for (int i = 0; i <= 35; ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.04 * i, 0.01 * i * i, 0.12);
    r.trajectory.push_back(pose);
  }
  const auto samples = sampleMotion(r, 0.1);
  ASSERT_EQ(samples.size(), 36U);
  for (int i : {0, 7, 20, 35}) {
    EXPECT_TRUE(samples[i].pose.isApprox(r.trajectory[i], 1e-12)) << i;
  }
}

TEST_F(PlannedMotion, JointStatesNameFlippersAndHoldTheWheels) {
  const RobotJoints j = robotJointsFromUrdf(readUrdf("tracked_robot.urdf"));
  const auto samples = sampleMotion(plan(), 0.25);
  const auto msg = jointStateMessage(samples[3], j, ros::Time(12.5));
  ASSERT_EQ(msg.name.size(), 10U);
  ASSERT_EQ(msg.position.size(), 10U);
  EXPECT_EQ(msg.header.stamp, ros::Time(12.5));
  EXPECT_EQ(msg.name[0], "front_left_flipper_joint");
  EXPECT_NEAR(msg.position[0], 0.4, 1e-12);
  EXPECT_NEAR(msg.position[3], 0.3, 1e-12);
  for (std::size_t k = 4; k < 10; ++k)
    EXPECT_EQ(msg.position[k], 0.0);
  // Without flipper angles only the wheels.
  auto r = plan();
  for (auto& p : r.path)
    p.flippers.clear();
  EXPECT_EQ(jointStateMessage(sampleMotion(r, 0.5)[1], j, ros::Time(1)).name.size(), 6U);
}

TEST_F(PlannedMotion, ResponseFieldsHaveOneCommandPerControl) {
  const RobotJoints j = defaultRobotJoints(true);
  const FlipperCommands c = flipperCommands(plan(), j, ros::Time(100.0));
  ASSERT_EQ(c.front.size(), 2U);  // the last state carries no control
  ASSERT_EQ(c.rear.size(), 2U);
  EXPECT_NEAR(c.front[0], 0.2, 1e-12);
  EXPECT_NEAR(c.front[1], -0.3, 1e-12);  // the pair's mean under independent control
  EXPECT_NEAR(c.rear[0], 0.3, 1e-12);
  EXPECT_NEAR(c.rear[1], 0.9, 1e-12);
  EXPECT_EQ(c.targets, (std::vector<double>{0.2, 0.2, 0.3, 0.3, -0.4, -0.2, 0.9, 0.9}));
  ASSERT_EQ(c.states.size(), 3U);
  EXPECT_EQ(c.states[1].header.stamp, ros::Time(101.5));
  EXPECT_EQ(c.states[2].name, j.flippers);
  EXPECT_EQ(c.states[2].position, plan().path[2].flippers);
  // A robot without flippers: all empty.
  auto r = plan();
  for (auto& p : r.path) {
    p.flippers.clear();
    p.flipper_targets.clear();
  }
  const FlipperCommands none = flipperCommands(r, defaultRobotJoints(false), ros::Time(1));
  EXPECT_TRUE(none.front.empty() && none.rear.empty() && none.targets.empty() &&
              none.states.empty());
}

TEST_F(PlannedMotion, RobotMarkersTurnTheFlippersAboutTheirAxles) {
  const RobotVisuals robot(readUrdf("tracked_robot.urdf"));
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(1.0, 2.0, 0.3);
  const auto rest = robot.markers(base, {}, "map", "planned_robot");
  const auto raised =
      robot.markers(base, {{"front_left_flipper_joint", 0.5}}, "map", "planned_robot");
  ASSERT_EQ(rest.markers.size(), robot.size());
  ASSERT_GE(robot.size(), 20U);
  int moved = 0;
  for (std::size_t i = 0; i < rest.markers.size(); ++i) {
    const auto& a = rest.markers[i].pose.position;
    const auto& b = raised.markers[i].pose.position;
    EXPECT_EQ(rest.markers[i].header.frame_id, "map");
    if (std::abs(a.x - b.x) + std::abs(a.z - b.z) < 1e-9) continue;
    ++moved;
    // A positive angle raises the tip: the flipper's visuals off the axle move up, not sideways.
    EXPECT_GT(b.z, a.z);
    EXPECT_DOUBLE_EQ(a.y, b.y);
    EXPECT_GT(a.y, 2.0);  // the left side
  }
  EXPECT_EQ(moved, 2);  // belt box and tip wheel; the big wheel sits on the axle
  // The flipper-less robot shows its belts, not wheels alone.
  const RobotVisuals plain(readUrdf("tracked_robot_flipperless.urdf"));
  EXPECT_GE(plain.size(), 7U + 12U);
  EXPECT_THROW(RobotVisuals("not xml"), Error);
}

}  // namespace
}  // namespace tracked_planner::ros_layer
