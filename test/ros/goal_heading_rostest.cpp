// The planner node with use_goal_heading (test/ros/goal_heading.test): the goal pose's yaw
// reaches the core as PlanRequest::goal_yaw, so the plan ends facing it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "rostest_helpers.h"
#include "tracked_planner/Octomap.h"
#include "tracked_planner/common/heading.h"
#include "tracked_planner/ros/octomap_conversions.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::ros_layer {
namespace {

using testing::callPlan;
using testing::pose;
using testing::waitFor;

double headingOfPose(const geometry_msgs::Pose& p) {
  const Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  return headingOf(q.normalized().toRotationMatrix());
}

TEST(GoalHeading, ThePlanEndsFacingTheGoalPosesHeading) {
  ros::NodeHandle nh;
  ASSERT_TRUE(ros::service::waitForService("/tracked_planner/plan", ros::Duration(30.0)));
  ros::Publisher map_pub = nh.advertise<tracked_planner::Octomap>("/octomap_binary", 1, true);
  const terrain::BuiltinWorld world = terrain::makeBuiltinWorld("flat", 0.05);
  tracked_planner::Octomap msg;
  treeToMessage(*world.tree, true, msg);
  msg.header.frame_id = "map";
  msg.header.stamp = ros::Time::now();
  map_pub.publish(msg);

  // 3 m ahead, arriving sideways: driving straight reaches the position, not the heading. The
  // same goal is asked for facing +y and facing -y with the same seed: a node ignoring the
  // orientation plans the same path twice, which cannot end within 20 degrees of both.
  const double tolerance = 20.0 * M_PI / 180.0;  // config/planner.yaml goal_yaw_tolerance_deg
  bool first = true;
  for (const double yaw : {M_PI / 2.0, -M_PI / 2.0}) {
    tracked_planner::Plan::Request req;
    req.start = pose("map", 0.0, 0.0, 0.0);
    req.goal = pose("map", 3.0, 0.0, 0.0);
    req.goal.pose.orientation.z = std::sin(yaw / 2.0);
    req.goal.pose.orientation.w = std::cos(yaw / 2.0);
    tracked_planner::Plan::Response res;
    // The map arrives asynchronously: the first request retries while the node has none.
    ASSERT_TRUE(waitFor(
        [&] {
          res = callPlan(req);
          return !first || res.message.find("no map") == std::string::npos;
        },
        20.0));
    first = false;
    ASSERT_EQ(res.status, "exact_solution") << res.message;
    EXPECT_TRUE(res.validated) << res.message;
    ASSERT_GE(res.path.poses.size(), 2U);
    const double end = headingOfPose(res.path.poses.back().pose);
    const double error = std::abs(std::remainder(end - yaw, 2.0 * M_PI));
    std::printf("goal heading %.3f rad: the plan ends at heading %.3f rad after %zu poses\n", yaw,
                end, res.path.poses.size());
    EXPECT_LE(error, tolerance + 1e-6)
        << "goal heading " << yaw << ": final heading off by " << error << " rad";
  }
}

}  // namespace
}  // namespace tracked_planner::ros_layer

int main(int argc, char** argv) {
  return tracked_planner::ros_layer::testing::rostestMain(argc, argv, "goal_heading_rostest");
}
