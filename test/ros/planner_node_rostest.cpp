// The planner node under a rostest master (test/ros/planner_node.test). The tests run in
// order: first without a map, then with the builtin step world published by the test.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <iostream>
#include <limits>

#include <actionlib/client/simple_action_client.h>
#include <nav_msgs/Path.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>
#include <Eigen/Geometry>

#include "rostest_helpers.h"
#include "tracked_planner/Octomap.h"
#include "tracked_planner/PlanAction.h"
#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/ros/octomap_conversions.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::ros_layer {
namespace {

using testing::callPlan;
using testing::pose;
using testing::requestFor;
using testing::slowed;
using testing::waitFor;

// A 5 cm step: still a platform to plan onto, but one the robot model climbs from any
// approach, so these tests exercise the node, not the search's luck at the 15 cm step the
// surface model only gets up at some angles (test_planning's step scenario covers that).
const terrain::BuiltinWorld& world() {
  static const terrain::BuiltinWorld w = terrain::makeBuiltinWorld("step:h=0.05", 0.05);
  return w;
}

tracked_planner::Plan::Request goodRequest() {
  return requestFor(world());
}

double groundOffset() {
  std::string path;
  EXPECT_TRUE(ros::param::get("/tracked_planner/robot_config", path));
  return physics::loadRobotConfig(path).vehicle.groundOffset();
}

// Checks an exact solution: starts at `start`, ends within the radius of the snapped goal.
void expectGoodPath(const tracked_planner::Plan::Response& res, double start_x, double start_y) {
  ASSERT_EQ(res.status, "exact_solution") << res.message;
  ASSERT_GE(res.path.poses.size(), 2U);
  EXPECT_EQ(res.path.header.frame_id, "map");
  const auto& first = res.path.poses.front().pose.position;
  EXPECT_NEAR(first.x, start_x, 0.15);
  EXPECT_NEAR(first.y, start_y, 0.15);
  const auto& last = res.path.poses.back().pose;
  Eigen::Quaterniond q(last.orientation.w, last.orientation.x, last.orientation.y,
                       last.orientation.z);
  const Eigen::Vector3d contact =
      Eigen::Vector3d(last.position.x, last.position.y, last.position.z) +
      q * Eigen::Vector3d(0, 0, -groundOffset());
  const double radius = 0.5;  // config/planner.yaml
  EXPECT_LE((contact - Eigen::Vector3d(res.goal.x, res.goal.y, res.goal.z)).norm(), radius + 0.05);
  EXPECT_FALSE(res.left.empty());
  EXPECT_EQ(res.left.size(), res.right.size());
  EXPECT_EQ(res.left.size(), res.durations.size());
  EXPECT_GT(res.propagations, 0U);
  EXPECT_GT(res.tree_states, 0U);
  EXPECT_TRUE(res.validated);
}

class PlannerNodeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_TRUE(ros::service::waitForService("/tracked_planner/plan", ros::Duration(30.0)));
  }
  ros::NodeHandle nh_;
};

TEST_F(PlannerNodeTest, NoMapYetIsAnError) {
  const auto res = callPlan(goodRequest());
  EXPECT_EQ(res.status, "error");
  EXPECT_NE(res.message.find("no map"), std::string::npos) << res.message;
}

TEST_F(PlannerNodeTest, PlansOnAPublishedMapAndPublishesMarkers) {
  static ros::Publisher map_pub =
      nh_.advertise<tracked_planner::Octomap>("/octomap_binary", 1, true);
  tracked_planner::Octomap msg;
  treeToMessage(*world().tree, true, msg);
  msg.header.frame_id = "map";
  msg.header.stamp = ros::Time::now();
  map_pub.publish(msg);

  nav_msgs::Path::ConstPtr path;
  visualization_msgs::MarkerArray::ConstPtr motions, vertices, footprints;
  auto s1 = nh_.subscribe<nav_msgs::Path>("/tracked_planner/path", 1,
                                          [&](const nav_msgs::Path::ConstPtr& m) { path = m; });
  using MA = visualization_msgs::MarkerArray;
  auto s2 = nh_.subscribe<MA>("/tracked_planner/expanded_motions", 1,
                              [&](const MA::ConstPtr& m) { motions = m; });
  auto s3 = nh_.subscribe<MA>("/tracked_planner/traversability", 1,
                              [&](const MA::ConstPtr& m) { vertices = m; });
  auto s4 = nh_.subscribe<MA>("/tracked_planner/robot_path", 1,
                              [&](const MA::ConstPtr& m) { footprints = m; });
  ASSERT_TRUE(waitFor(
      [&] {
        return s1.getNumPublishers() && s2.getNumPublishers() && s3.getNumPublishers() &&
               s4.getNumPublishers();
      },
      10.0));
  ros::Duration(0.5).sleep();  // the node's side of the connections

  // The map arrives asynchronously: retry while the node still has none.
  tracked_planner::Plan::Response res;
  ASSERT_TRUE(waitFor(
      [&] {
        res = callPlan(goodRequest());
        return res.message.find("no map") == std::string::npos;
      },
      20.0));
  expectGoodPath(res, world().start[0], world().start[1]);

  ASSERT_TRUE(waitFor([&] { return path && motions && vertices && footprints; }, 10.0));
  EXPECT_EQ(path->poses.size(), res.path.poses.size());
  ASSERT_EQ(motions->markers.size(), 2U);  // DELETEALL, then the LINE_LIST
  EXPECT_EQ(motions->markers[1].type, visualization_msgs::Marker::LINE_LIST);
  EXPECT_GT(motions->markers[1].points.size(), 0U);
  EXPECT_EQ(motions->markers[1].points.size(), motions->markers[1].colors.size());
  ASSERT_EQ(vertices->markers.size(), 2U);
  EXPECT_GT(vertices->markers[1].points.size(), 100U);
  EXPECT_GT(footprints->markers.size(), 2U);
}

TEST_F(PlannerNodeTest, BadRequestsGetTypedStatuses) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* what;
    std::function<void(tracked_planner::Plan::Request&)> change;
    const char* status;
    const char* words;  // the message must contain them
  };
  const std::vector<Case> cases = {
      {"NaN goal", [&](auto& r) { r.goal.pose.position.x = nan; }, "invalid_goal",
       "goal is not finite"},
      {"infinite goal", [&](auto& r) { r.goal.pose.position.z = -inf; }, "invalid_goal",
       "goal is not finite"},
      {"NaN goal orientation", [&](auto& r) { r.goal.pose.orientation.w = nan; }, "invalid_goal",
       "goal orientation is not finite"},
      {"goal off the map", [](auto& r) { r.goal = pose("map", 80.0, 80.0, 0.0); }, "invalid_goal",
       "goal"},
      {"unknown planner", [](auto& r) { r.planner = "astar"; }, "invalid_input",
       "unknown planner 'astar'"},
      {"negative time limit", [](auto& r) { r.time_limit = -1.0; }, "invalid_input",
       "time_limit must be >= 0"},
      {"NaN time limit", [&](auto& r) { r.time_limit = nan; }, "invalid_input",
       "time_limit must be >= 0"},
      {"huge time limit", [](auto& r) { r.time_limit = 1e12; }, "invalid_input",
       "time_limit must be at most one day"},
      {"k < 0", [](auto& r) { r.controls_per_step = -1; }, "invalid_input",
       "controls_per_step must be in [1, 1024]"},
      {"k = 10^6", [](auto& r) { r.controls_per_step = 1000000; }, "invalid_input",
       "controls_per_step must be in [1, 1024]"},
      {"negative goal radius", [](auto& r) { r.goal_radius = -0.5; }, "invalid_input",
       "goal_radius must be >= 0"},
      {"goal frame tf does not know", [](auto& r) { r.goal.header.frame_id = "nowhere"; },
       "invalid_goal", "goal frame 'nowhere' has no transform to 'map'"},
      {"start frame tf does not know", [](auto& r) { r.start.header.frame_id = "nowhere"; },
       "invalid_start", "start frame 'nowhere' has no transform to 'map'"},
      {"NaN start", [&](auto& r) { r.start.pose.position.y = nan; }, "invalid_start",
       "start is not finite"},
      {"infinite start orientation", [&](auto& r) { r.start.pose.orientation.z = inf; },
       "invalid_start", "start orientation is not finite"},
      {"robot pose without tf", [](auto& r) { r.start.header.frame_id = ""; }, "invalid_start",
       "no robot pose (tf map -> base_link)"},
  };
  for (const auto& c : cases) {
    auto req = goodRequest();
    c.change(req);
    const auto res = callPlan(req);
    EXPECT_EQ(res.status, c.status) << c.what << ": " << res.message;
    EXPECT_NE(res.message.find(c.words), std::string::npos) << c.what << ": " << res.message;
    EXPECT_TRUE(res.path.poses.empty()) << c.what;
  }
  // The node survived all of them. Zero quaternions (orientation left out) and zero k and
  // time limit (the configured defaults) are fine.
  auto req = goodRequest();
  req.start.pose.orientation.w = 0.0;
  req.goal.pose.orientation.w = 0.0;
  req.controls_per_step = 0;
  req.time_limit = 0.0;
  expectGoodPath(callPlan(req), world().start[0], world().start[1]);
}

tracked_planner::Plan::Request slowRequest(double time_limit) {
  return slowed(goodRequest(), time_limit);
}

TEST_F(PlannerNodeTest, ConcurrentRequestIsRefused) {
  auto first = std::async(std::launch::async, [] { return callPlan(slowRequest(3.0)); });
  ros::Duration(1.0).sleep();
  ASSERT_NE(first.wait_for(std::chrono::seconds(0)), std::future_status::ready);
  const auto second = callPlan(goodRequest());
  EXPECT_EQ(second.status, "error");
  EXPECT_NE(second.message.find("another plan is running"), std::string::npos) << second.message;
  const auto res = first.get();
  EXPECT_TRUE(res.status == "approximate_solution" || res.status == "timeout") << res.status;
  EXPECT_EQ(res.message.rfind("time limit reached", 0), 0u) << res.message;
  // Free again afterwards.
  expectGoodPath(callPlan(goodRequest()), world().start[0], world().start[1]);
}

TEST_F(PlannerNodeTest, PlansFromTheRobotTfPose) {
  tf2_ros::StaticTransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped tf;
  tf.header.stamp = ros::Time::now();
  tf.header.frame_id = "map";
  tf.child_frame_id = "base_link";
  tf.transform.translation.x = 0.2;
  tf.transform.translation.z = groundOffset();
  tf.transform.rotation.w = 1.0;
  broadcaster.sendTransform(tf);
  auto req = goodRequest();
  req.start.header.frame_id = "";
  tracked_planner::Plan::Response res;
  waitFor(
      [&] {
        res = callPlan(req);
        return res.status != "invalid_start";
      },
      10.0);
  expectGoodPath(res, 0.2, 0.0);

  // A goal in the robot's frame goes through tf too: 4.8 m ahead of base_link.
  req.goal = pose("base_link", world().goal[0] - 0.2, 0.0, world().goal[2] - groundOffset());
  res = callPlan(req);
  expectGoodPath(res, 0.2, 0.0);
}

tracked_planner::PlanGoal actionGoal() {
  tracked_planner::PlanGoal goal;
  const auto req = goodRequest();
  goal.start = req.start;
  goal.goal = req.goal;
  goal.time_limit = 30.0;
  return goal;
}

TEST_F(PlannerNodeTest, ActionSucceeds) {
  actionlib::SimpleActionClient<tracked_planner::PlanAction> client("/tracked_planner/plan_action",
                                                                    false);
  ASSERT_TRUE(client.waitForServer(ros::Duration(10.0)));
  int feedbacks = 0;  // about one a second: a 1-3 s plan may send none
  client.sendGoal(actionGoal(), {}, {},
                  [&](const tracked_planner::PlanFeedbackConstPtr&) { ++feedbacks; });
  ASSERT_TRUE(client.waitForResult(ros::Duration(60.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED);
  EXPECT_EQ(client.getResult()->status, "exact_solution") << client.getResult()->message;
  EXPECT_FALSE(client.getResult()->path.poses.empty());
  std::cout << "feedback messages: " << feedbacks << std::endl;
}

TEST_F(PlannerNodeTest, ActionCancelStopsThePlan) {
  actionlib::SimpleActionClient<tracked_planner::PlanAction> client("/tracked_planner/plan_action",
                                                                    false);
  ASSERT_TRUE(client.waitForServer(ros::Duration(10.0)));
  // Cancelled as soon as the server accepts it. A cancel sent before that acknowledgement races
  // inside actionlib's client: a status message the server published before it saw the goal,
  // arriving after the cancel, marks the goal LOST (seen once in CI under load). A goal radius
  // of 1 mm, which no motion ends in, keeps the plan from finishing before the cancel arrives.
  auto goal = actionGoal();
  goal.goal_radius = 0.001;
  goal.controls_per_step = 1024;
  std::atomic<bool> active{false};
  client.sendGoal(goal, {}, [&] { active = true; });
  ASSERT_TRUE(waitFor([&] { return active.load(); }, 20.0));
  client.cancelGoal();
  ASSERT_TRUE(client.waitForResult(ros::Duration(20.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::PREEMPTED)
      << client.getState().toString();
  EXPECT_NE(client.getResult()->message.find("cancelled"), std::string::npos)
      << client.getResult()->message;
  // The node is free again afterwards.
  expectGoodPath(callPlan(goodRequest()), world().start[0], world().start[1]);
}

// Cancel in the middle of a search that cannot reach its goal: the result (the best partial
// path, marked approximate) must arrive within a second of the cancel.
TEST_F(PlannerNodeTest, ActionCancelMidSearchReturnsWithinASecond) {
  actionlib::SimpleActionClient<tracked_planner::PlanAction> client("/tracked_planner/plan_action",
                                                                    false);
  ASSERT_TRUE(client.waitForServer(ros::Duration(10.0)));
  auto goal = actionGoal();
  goal.goal_radius = 0.001;  // unreachable: the search runs until the cancel
  goal.controls_per_step = 1024;
  std::atomic<bool> searching{false};
  client.sendGoal(goal, {}, {}, [&](const tracked_planner::PlanFeedbackConstPtr&) {
    searching = true;  // the first feedback comes when the search starts
  });
  ASSERT_TRUE(waitFor([&] { return searching.load(); }, 20.0));
  ros::Duration(1.5).sleep();  // in the middle of the search
  const auto t0 = std::chrono::steady_clock::now();
  client.cancelGoal();
  ASSERT_TRUE(client.waitForResult(ros::Duration(20.0)));
  const double latency =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "action cancel -> result: " << latency << " s" << std::endl;
  EXPECT_LT(latency, 1.0);
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::PREEMPTED)
      << client.getState().toString();
  const auto& res = *client.getResult();
  EXPECT_TRUE(res.status == "approximate_solution" || res.status == "timeout") << res.status;
  EXPECT_EQ(res.message.rfind("cancelled", 0), 0u) << res.message;
  EXPECT_GT(res.propagations, 0U);
  expectGoodPath(callPlan(goodRequest()), world().start[0], world().start[1]);
}

}  // namespace
}  // namespace tracked_planner::ros_layer

int main(int argc, char** argv) {
  return tracked_planner::ros_layer::testing::rostestMain(argc, argv, "planner_node_rostest");
}
