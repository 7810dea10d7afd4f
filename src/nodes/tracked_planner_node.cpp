// The ROS node `tracked_planner` (see tracked_planner::ros_layer::PlannerNode).
#include <ros/ros.h>

#include "tracked_planner/common/status.h"
#include "tracked_planner/ros/planner_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "tracked_planner");
  // Outlives the try block: the last NodeHandle going shuts ROS (and its logging) down.
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    tracked_planner::ros_layer::PlannerNode node(nh, pnh);
    // Several threads: a map or a refused request is handled while a plan runs.
    ros::AsyncSpinner spinner(4);
    spinner.start();
    ros::waitForShutdown();
  } catch (const tracked_planner::Error& e) {
    ROS_FATAL("tracked_planner: %s", e.what());
    return 1;
  }
  return 0;
}
