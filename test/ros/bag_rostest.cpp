// A recorded bag into a fresh planner (test/ros/bag.test): record the map publisher's
// message into a bag with the rosbag API, play it with `rosbag play`, plan on it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "rostest_helpers.h"
#include "tracked_planner/Octomap.h"

namespace tracked_planner::ros_layer {
namespace {

using testing::callPlan;
using testing::pose;
using testing::waitFor;

TEST(BagTest, PlaysARecordedMapIntoAFreshNode) {
  ros::NodeHandle nh;
  ASSERT_TRUE(ros::service::waitForService("/tracked_planner/plan", ros::Duration(30.0)));

  // Record: the latched map of the publisher, under the topic the planner listens to.
  tracked_planner::Octomap::ConstPtr map;
  auto sub = nh.subscribe<tracked_planner::Octomap>(
      "/recorded_map", 1, [&](const tracked_planner::Octomap::ConstPtr& m) { map = m; });
  ASSERT_TRUE(waitFor([&] { return map != nullptr; }, 30.0));
  const std::string bag_path = "/tmp/tracked_planner_rostest_" + std::to_string(getpid()) + ".bag";
  {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Write);
    bag.write("/octomap_binary", ros::Time::now(), *map);
  }
  {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
    rosbag::View view(bag);
    ASSERT_EQ(view.size(), 1U);
  }

  tracked_planner::Plan::Request req;
  req.start = pose("map", 0.0, 0.0, 0.0);
  req.goal = pose("map", 3.0, 0.0, 0.0);
  req.time_limit = 30.0;
  EXPECT_EQ(callPlan(req).status, "error") << "the fresh node must have no map before the bag";

  // Play (ROS_MASTER_URI comes from rostest); -d gives subscribers time to connect.
  const std::string cmd = "rosbag play -q -d 1 " + bag_path;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

  tracked_planner::Plan::Response res;
  ASSERT_TRUE(waitFor(
      [&] {
        res = callPlan(req);
        return res.message.find("no map") == std::string::npos;
      },
      20.0));
  EXPECT_EQ(res.status, "exact_solution") << res.message;
  EXPECT_FALSE(res.path.poses.empty());
  std::remove(bag_path.c_str());
}

}  // namespace
}  // namespace tracked_planner::ros_layer

int main(int argc, char** argv) {
  return tracked_planner::ros_layer::testing::rostestMain(argc, argv, "bag_rostest");
}
