#pragma once

#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include "tracked_planner/Octomap.h"
#include "tracked_planner/ros/node_params.h"

namespace tracked_planner::ros_layer {

/// @brief Publishes a map file or builtin world as a latched `octomap_binary` (Debian ships
/// no octomap_server), optionally with a static tf frame_id -> robot_frame at the start pose
/// so demos and tests have a robot to plan from. Also latches the occupied cells as a
/// MarkerArray on `occupied_cells_vis_array` for rviz.
class MapPublisher {
 public:
  /// @brief Reads the parameters and loads the map; throws Error naming a bad parameter.
  MapPublisher(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void publish();

  ros::NodeHandle nh_;
  MapPublisherParams params_;
  tracked_planner::Octomap msg_;
  ros::Publisher pub_;
  ros::Publisher cells_pub_;
  ros::Timer timer_;
  tf2_ros::StaticTransformBroadcaster tf_broadcaster_;
};

}  // namespace tracked_planner::ros_layer
