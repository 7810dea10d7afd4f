#pragma once

#include <string>
#include <type_traits>

#include <ros/ros.h>

#include "tracked_planner/common/status.h"

namespace tracked_planner::ros_layer {

namespace detail {
template <class Node, class = void>
struct HasShutdown : std::false_type {};
template <class Node>
struct HasShutdown<Node, std::void_t<decltype(std::declval<Node&>().shutdown())>> : std::true_type {
};
}  // namespace detail

/// @brief The whole main() of a node class `Node(nh, pnh)`: init, construct, spin on
/// `threads` threads until shutdown. A construction Error (a bad parameter) is logged with
/// ROS_FATAL and exits 1.
///
/// On shutdown `Node::shutdown()` (when it exists) runs before the spinner stops: the spinner
/// joins its threads, so a callback still planning must be told to stop first.
template <class Node>
int runNode(int argc, char** argv, const std::string& name, int threads) {
  ros::init(argc, argv, name);
  // Outlives the try block: the last NodeHandle going shuts ROS (and its logging) down.
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    Node node(nh, pnh);
    ros::AsyncSpinner spinner(threads);
    spinner.start();
    ros::waitForShutdown();
    if constexpr (detail::HasShutdown<Node>::value) node.shutdown();
    spinner.stop();
  } catch (const Error& e) {
    ROS_FATAL("%s: %s", name.c_str(), e.what());
    return 1;
  }
  return 0;
}

}  // namespace tracked_planner::ros_layer
