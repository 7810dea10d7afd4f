#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "tracked_planner/Plan.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::ros_layer::testing {

/// @brief Polls `done` (the async spinner delivers messages meanwhile) for up to `seconds`.
inline bool waitFor(const std::function<bool()>& done, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return done();
}

/// @brief A pose in `frame` with no rotation.
inline geometry_msgs::PoseStamped pose(const std::string& frame, double x, double y, double z) {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = frame;
  p.pose.position.x = x;
  p.pose.position.y = y;
  p.pose.position.z = z;
  p.pose.orientation.w = 1.0;
  return p;
}

/// @brief A plan request from `world`'s start to its goal, 30 s, everything else default.
inline tracked_planner::Plan::Request requestFor(const terrain::BuiltinWorld& world) {
  tracked_planner::Plan::Request req;
  req.start = pose("map", world.start[0], world.start[1], world.start[2]);
  req.goal = pose("map", world.goal[0], world.goal[1], world.goal[2]);
  req.time_limit = 30.0;
  return req;
}

/// @brief `req` made a request that cannot finish before `time_limit`: a goal radius of 1 mm,
/// which no motion ends in, and 1024 candidates per expansion.
inline tracked_planner::Plan::Request slowed(tracked_planner::Plan::Request req,
                                             double time_limit) {
  req.goal_radius = 0.001;
  req.controls_per_step = 1024;
  req.time_limit = time_limit;
  return req;
}

/// @brief Calls a plan service (default /tracked_planner/plan); a failed call itself gives the
/// status "service call failed".
inline tracked_planner::Plan::Response callPlan(
    const tracked_planner::Plan::Request& req,
    const std::string& service = "/tracked_planner/plan") {
  tracked_planner::Plan srv;
  srv.request = req;
  if (!ros::service::call(service, srv)) {
    srv.response.status = "service call failed";
  }
  return srv.response;
}

/// @brief The main() of every rostest: gtest and ROS initialised, two spinner threads deliver
/// messages while the tests wait, ROS shut down at the end.
inline int rostestMain(int argc, char** argv, const std::string& name) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, name);
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}

}  // namespace tracked_planner::ros_layer::testing
