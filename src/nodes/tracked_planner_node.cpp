// The ROS node `tracked_planner` (see tracked_planner::ros_layer::PlannerNode).
#include "tracked_planner/ros/node_main.h"
#include "tracked_planner/ros/planner_node.h"

int main(int argc, char** argv) {
  // Several threads: a map or a refused request is handled while a plan runs.
  return tracked_planner::ros_layer::runNode<tracked_planner::ros_layer::PlannerNode>(
      argc, argv, "tracked_planner", 4);
}
