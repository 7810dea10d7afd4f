// The ROS node `map_publisher` (see tracked_planner::ros_layer::MapPublisher).
#include <ros/ros.h>

#include "tracked_planner/common/status.h"
#include "tracked_planner/ros/map_publisher.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "map_publisher");
  // Outlives the try block: the last NodeHandle going shuts ROS (and its logging) down.
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    tracked_planner::ros_layer::MapPublisher publisher(nh, pnh);
    ros::spin();
  } catch (const tracked_planner::Error& e) {
    ROS_FATAL("map_publisher: %s", e.what());
    return 1;
  }
  return 0;
}
