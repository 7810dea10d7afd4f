// The node on a real map (test/ros/real_scan_bag.test, issue 15): the map publisher loads the
// shared scan (../shared/data beside the repository) at 0.1 m, unconditioned, as a sensor's
// map arrives, with the robot's tf; the test records the map (connection header kept, so it
// replays latched) and the robot's pose as /tf at 10 Hz, both stamped an hour ago, into a bag,
// stops the publisher, runs `roslaunch tracked_planner bag.launch bag:=FILE` and asks `~plan`
// from the robot's tf pose to a goal on the scan's open ground.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <string>
#include <vector>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>
#include <boost/function.hpp>

#include "rostest_helpers.h"
#include "tracked_planner/Octomap.h"

namespace tracked_planner::ros_layer {
namespace {

using testing::callPlan;
using testing::pose;
using testing::waitFor;

const std::string kScan = std::string(TP_SHARED_DATA_DIR) + "/tvs_scan_0000_ds0.1.pcd";

// Open ground of the scan: plans exact in 5-16 s with the CLI (docs/findings.md, issue 15).
constexpr double kStartX = 2.0, kStartY = 0.0, kStartZ = 0.1;
constexpr double kGoalX = 10.0, kGoalY = -5.0, kGoalZ = 0.0;
// Seeds 1-7 all plan exact and validated with the CLI (7 383 to 40 331 propagations); seed 6
// is the cheapest (7 383, 4.9 s at load 3.5) and the plan is deterministic, the node's the
// same as the CLI's, so the time limit is only the margin for a loaded machine.
constexpr unsigned kSeed = 6;
constexpr double kTimeLimit = 60.0;

std::string binaryDir() {
  char self[4096] = {};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  const std::string path(self, n > 0 ? static_cast<std::size_t>(n) : 0);
  return path.substr(0, path.rfind('/'));
}

// A child process (argv[0] looked up in PATH) that dies with the test and is stopped with
// SIGINT, as Ctrl-C stops it, then SIGKILL if it has not exited within `grace` seconds.
class Child {
 public:
  explicit Child(const std::vector<std::string>& args) {
    pid_ = fork();
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      std::vector<char*> argv;
      for (const auto& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execvp(argv[0], argv.data());
      _exit(127);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() { stop(); }

  bool started() const { return pid_ > 0; }

  /// Stops the child; true when it exited on its own after SIGINT.
  bool stop(double grace = 30.0) {
    if (pid_ <= 0) return true;
    kill(pid_, SIGINT);
    int status = 0;
    const bool exited = waitFor([&] { return waitpid(pid_, &status, WNOHANG) == pid_; }, grace);
    if (!exited) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status, 0);
    }
    pid_ = -1;
    return exited;
  }

 private:
  pid_t pid_ = -1;
};

TEST(RealScanBagTest, PlansOnTheRealScanPlayedFromABag) {
  if (access(kScan.c_str(), R_OK) != 0) {
    GTEST_SKIP() << "the real scan " << kScan << " is absent (../shared/data beside the "
                 << "repository): nothing to record";
  }
  ros::NodeHandle nh;
  std::mutex mutex;
  std::vector<ros::MessageEvent<tracked_planner::Octomap const>> maps;
  std::vector<ros::MessageEvent<tf2_msgs::TFMessage const>> tfs;
  boost::function<void(const ros::MessageEvent<tracked_planner::Octomap const>&)> on_map =
      [&](const ros::MessageEvent<tracked_planner::Octomap const>& e) {
        std::lock_guard<std::mutex> lock(mutex);
        maps.push_back(e);
      };
  boost::function<void(const ros::MessageEvent<tf2_msgs::TFMessage const>&)> on_tf =
      [&](const ros::MessageEvent<tf2_msgs::TFMessage const>& e) {
        std::lock_guard<std::mutex> lock(mutex);
        tfs.push_back(e);
      };
  auto map_sub = nh.subscribe<const ros::MessageEvent<tracked_planner::Octomap const>&>(
      "/recorded_map", 1, on_map);
  auto tf_sub =
      nh.subscribe<const ros::MessageEvent<tf2_msgs::TFMessage const>&>("/tf_static", 1, on_tf);

  // The scan as a sensor map: raw voxels at 0.1 m (the node conditions what it receives), the
  // robot standing at the start (its ground contact; the publisher adds the ground offset).
  const auto record0 = std::chrono::steady_clock::now();
  {
    Child publisher({binaryDir() + "/map_publisher_node", "__name:=scan_publisher",
                     "octomap_binary:=recorded_map", "_map:=" + kScan, "_resolution:=0.1",
                     "_rate:=0.0", "_publish_robot_tf:=true",
                     "_robot_config:=" + std::string(TP_SOURCE_DIR) + "/config/robot.yaml",
                     "_start_x:=" + std::to_string(kStartX), "_start_y:=" + std::to_string(kStartY),
                     "_start_z:=" + std::to_string(kStartZ), "_start_yaw:=0.0"});
    ASSERT_TRUE(publisher.started());
    ASSERT_TRUE(waitFor(
        [&] {
          std::lock_guard<std::mutex> lock(mutex);
          return !maps.empty() && !tfs.empty();
        },
        60.0))
        << "no map on /recorded_map or no tf on /tf_static from the map publisher";
    EXPECT_TRUE(publisher.stop());
  }
  map_sub.shutdown();
  tf_sub.shutdown();
  const auto& map = *maps.front().getConstMessage();
  EXPECT_TRUE(map.binary);
  EXPECT_DOUBLE_EQ(map.resolution, 0.1);
  EXPECT_EQ(map.header.frame_id, "map");
  ASSERT_EQ(tfs.front().getConstMessage()->transforms.size(), 1U);
  EXPECT_EQ(tfs.front().getConstMessage()->transforms[0].child_frame_id, "base_link");

  const std::string bag_path =
      "/tmp/tracked_planner_real_scan_" + std::to_string(getpid()) + ".bag";
  // A robot's bag: the map, and the robot's pose on /tf at 10 Hz as localisation publishes it,
  // stamped when they were recorded (an hour ago): the node must take the bag's clock.
  const ros::Time recorded = ros::Time::now() - ros::Duration(3600.0);
  constexpr int kPoses = 30;
  {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Write);
    bag.write("/octomap_binary", recorded, maps.front().getConstMessage(),
              maps.front().getConnectionHeaderPtr());
    for (int i = 0; i < kPoses; ++i) {
      tf2_msgs::TFMessage tf = *tfs.front().getConstMessage();
      const ros::Time stamp = recorded + ros::Duration(0.1 * i);
      tf.transforms[0].header.stamp = stamp;
      bag.write("/tf", stamp, tf);
    }
  }
  {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
    rosbag::View view(bag);
    ASSERT_EQ(view.size(), 1U + kPoses);
    for (const rosbag::ConnectionInfo* c : view.getConnections()) {
      if (c->topic != "/octomap_binary") continue;
      EXPECT_EQ(c->header->count("latching") ? c->header->at("latching") : "", "1")
          << c->topic << " must replay latched";
    }
  }
  std::cout << "recorded " << map.data.size() << " bytes of map and the robot's tf in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - record0).count()
            << " s" << std::endl;
  ASSERT_FALSE(ros::service::exists("/tracked_planner/plan", false))
      << "a planner is already running: the test must start bag.launch's";

  // The user's command; ROS_MASTER_URI from rostest.
  Child launch({"roslaunch", "tracked_planner", "bag.launch", "bag:=" + bag_path});
  ASSERT_TRUE(launch.started());
  ASSERT_TRUE(ros::service::waitForService("/tracked_planner/plan", ros::Duration(60.0)));

  tracked_planner::Plan::Request req;  // start: empty frame, the robot's tf pose
  req.goal = pose("map", kGoalX, kGoalY, kGoalZ);
  req.time_limit = kTimeLimit;
  req.seed = kSeed;
  tracked_planner::Plan::Response res;
  const auto plan0 = std::chrono::steady_clock::now();
  // Until the bag has played in (-d 2) and the node has conditioned the map and read the tf.
  ASSERT_TRUE(waitFor(
      [&] {
        res = callPlan(req);
        return res.message.find("no map") == std::string::npos &&
               res.message.find("no robot pose") == std::string::npos;
      },
      60.0))
      << res.status << ": " << res.message;
  std::cout << "plan: " << res.status << " in " << res.planning_time << " s (" << res.propagations
            << " propagations, wall "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - plan0).count()
            << " s since the launch's service came up): " << res.message << std::endl;
  EXPECT_EQ(res.status, "exact_solution") << res.message << " (seed " << res.seed << ")";
  EXPECT_TRUE(res.validated) << "validation ended " << res.validation_goal_distance
                             << " m from the goal";
  EXPECT_EQ(res.seed, kSeed);
  // The start is the bag's tf pose placed on the scanned floor.
  EXPECT_NEAR(res.start.x, kStartX, 1e-3);
  EXPECT_NEAR(res.start.y, kStartY, 1e-3);
  EXPECT_NEAR(res.start.z, kStartZ, 0.3);
  EXPECT_NEAR(res.goal.x, kGoalX, 0.2);
  EXPECT_NEAR(res.goal.y, kGoalY, 0.2);
  ASSERT_FALSE(res.path.poses.empty());
  EXPECT_EQ(res.path.header.frame_id, "map");
  EXPECT_FALSE(res.durations.empty());
  const auto& end = res.path.poses.back().pose.position;
  const double goal_radius = 0.5;  // config/planner.yaml
  EXPECT_LT(std::hypot(end.x - res.goal.x, end.y - res.goal.y), goal_radius + 0.15)
      << "path ends at (" << end.x << ", " << end.y << ")";
  EXPECT_LE(res.goal_distance, goal_radius);
  EXPECT_LE(res.validation_goal_distance, goal_radius);

  EXPECT_TRUE(launch.stop()) << "roslaunch did not exit within 30 s of SIGINT";
  std::remove(bag_path.c_str());
}

}  // namespace
}  // namespace tracked_planner::ros_layer

int main(int argc, char** argv) {
  return tracked_planner::ros_layer::testing::rostestMain(argc, argv, "real_scan_bag_rostest");
}
