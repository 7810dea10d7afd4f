#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "tracked_planner/Octomap.h"
#include "tracked_planner/Plan.h"
#include "tracked_planner/PlanAction.h"
#include "tracked_planner/planning/tracked_planner.h"
#include "tracked_planner/ros/motion_playback.h"
#include "tracked_planner/ros/node_params.h"
#include "tracked_planner/ros/planned_motion.h"

namespace tracked_planner::ros_layer {

/// @brief The request fields shared by the `~plan` service and the `~plan_action` goal.
struct PlanQuery {
  geometry_msgs::PoseStamped start;  ///< empty frame_id: the robot's tf pose
  geometry_msgs::PoseStamped goal;   ///< empty frame_id: the map frame
  double goal_radius = 0.0;          ///< 0: default
  std::string planner;               ///< empty: default
  int controls_per_step = 0;         ///< 0: default
  double time_limit = 0.0;           ///< 0: default, < 0 invalid
  std::uint32_t seed = 0;            ///< 0: default
};

/// @brief The ROS node `tracked_planner`: maps and goals in, plans and debug markers out.
///
/// Thin: it translates ROS to planning::TrackedPlanner and back. One plan runs at a time; a
/// request arriving while a plan runs is refused (status `error`), never queued, so callers
/// learn at once and can retry. A map arriving during a plan replaces the planner for the
/// next plan; the running plan keeps its own shared copy of the old one. A map over the
/// configured limits (node params max_map_*) is refused before it is allocated.
class PlannerNode {
 public:
  /// @brief Reads the parameters (throws Error naming a bad one) and advertises everything.
  PlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh);

  /// @brief Plans a query and publishes path and markers; never throws. `cancel` and
  /// `progress` may be null.
  planning::PlanResult plan(const PlanQuery& query, const std::atomic<bool>* cancel = nullptr,
                            std::function<void(const planning::PlanProgress&)> progress = {});

  /// @brief Cancels a running plan (it returns its partial result within a second) and refuses
  /// new ones; call before stopping the spinner, which waits for running callbacks.
  void shutdown();

 private:
  void onMap(const tracked_planner::Octomap::ConstPtr& msg);
  void refuseMap(const tracked_planner::Octomap::ConstPtr& msg, Status status,
                 const std::string& why);
  void onGoal(const geometry_msgs::PoseStamped::ConstPtr& msg);
  bool onPlanService(tracked_planner::Plan::Request& req, tracked_planner::Plan::Response& res);
  void onPlanAction(const tracked_planner::PlanGoalConstPtr& goal);

  // Translates the query into a core request; throws Error with the typed status.
  planning::PlanRequest makeRequest(const PlanQuery& query) const;
  geometry_msgs::PoseStamped toMapFrame(const geometry_msgs::PoseStamped& pose, Status status,
                                        const std::string& what) const;
  void publish(const planning::PlanResult& result, planning::TrackedPlanner& planner);
  std::shared_ptr<planning::TrackedPlanner> currentPlanner();

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  PlannerNodeParams params_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;

  std::mutex planner_mutex_;  // guards planner_ (swapped by onMap)
  std::shared_ptr<planning::TrackedPlanner> planner_;
  tracked_planner::Octomap::ConstPtr last_map_;          // to skip identical republished maps
  tracked_planner::Octomap::ConstPtr last_refused_map_;  // to report a repeated bad map once
  std::atomic<bool> busy_{false};
  std::atomic<bool> shutdown_{false};  // cancels the running plan, refuses new ones

  ros::Subscriber map_sub_;
  ros::Subscriber goal_sub_;
  ros::Subscriber simple_goal_sub_;
  ros::ServiceServer plan_service_;
  ros::Publisher path_pub_;
  ros::Publisher motions_pub_;
  ros::Publisher traversability_pub_;
  ros::Publisher robot_path_pub_;
  std::unique_ptr<actionlib::SimpleActionServer<tracked_planner::PlanAction>> action_server_;
  std::atomic<bool> action_cancel_{false};
  RobotJoints joints_;  // from robot_description, else the shipped URDF's names
  std::unique_ptr<MotionPlayback> playback_;  // last: its thread stops before the rest goes
};

}  // namespace tracked_planner::ros_layer
