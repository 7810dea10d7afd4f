#include "tracked_planner/ros/map_publisher.h"

#include <cmath>

#include "tracked_planner/common/status.h"
#include "tracked_planner/ros/markers.h"
#include "tracked_planner/ros/octomap_conversions.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/map_loader.h"

namespace tracked_planner::ros_layer {

MapPublisher::MapPublisher(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), params_(loadMapPublisherParams(pnh)) {
  std::shared_ptr<octomap::OcTree> tree;
  Eigen::Vector4d start = Eigen::Vector4d::Zero();
  const std::string prefix = "builtin:";
  try {
    if (params_.map.rfind(prefix, 0) == 0) {
      const auto world =
          terrain::makeBuiltinWorld(params_.map.substr(prefix.size()), params_.resolution);
      tree = world.tree;
      start = world.start;
    } else {
      terrain::MapLoadOptions options;
      options.resolution = params_.resolution;
      options.warn = [](const std::string& message) {
        ROS_WARN("map_publisher: %s", message.c_str());
      };
      tree = terrain::loadMap(params_.map, options);
    }
  } catch (const Error& e) {
    throw Error(e.status(), "parameter " + pnh.resolveName("map") + ": " + e.what());
  }
  if (params_.has_start) {
    start = Eigen::Vector4d(params_.start_x, params_.start_y, params_.start_z, params_.start_yaw);
  }
  treeToMessage(*tree, params_.binary, msg_);
  msg_.header.frame_id = params_.frame_id;
  pub_ = nh_.advertise<tracked_planner::Octomap>("octomap_binary", 1, /*latch=*/true);
  cells_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("occupied_cells_vis_array", 1, true);
  cells_pub_.publish(occupiedCellMarkers(*tree, params_.frame_id));

  if (params_.publish_robot_tf) {
    // The robot standing at the start: base_link is ground_offset above the contact point.
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = ros::Time::now();
    tf.header.frame_id = params_.frame_id;
    tf.child_frame_id = params_.robot_frame;
    tf.transform.translation.x = start[0];
    tf.transform.translation.y = start[1];
    tf.transform.translation.z = start[2] + params_.ground_offset;
    tf.transform.rotation.z = std::sin(start[3] / 2.0);
    tf.transform.rotation.w = std::cos(start[3] / 2.0);
    tf_broadcaster_.sendTransform(tf);
  }
  publish();
  if (params_.rate > 0.0) {
    timer_ = nh_.createTimer(ros::Duration(1.0 / params_.rate),
                             [this](const ros::TimerEvent&) { publish(); });
  }
  ROS_INFO("map_publisher: %s (%.3f m, %zu bytes) on %s in frame %s", params_.map.c_str(),
           tree->getResolution(), msg_.data.size(), pub_.getTopic().c_str(),
           params_.frame_id.c_str());
}

void MapPublisher::publish() {
  msg_.header.stamp = ros::Time::now();
  pub_.publish(msg_);
}

}  // namespace tracked_planner::ros_layer
