// The ROS node `map_publisher` (see tracked_planner::ros_layer::MapPublisher).
#include "tracked_planner/ros/map_publisher.h"
#include "tracked_planner/ros/node_main.h"

int main(int argc, char** argv) {
  return tracked_planner::ros_layer::runNode<tracked_planner::ros_layer::MapPublisher>(
      argc, argv, "map_publisher", 1);
}
