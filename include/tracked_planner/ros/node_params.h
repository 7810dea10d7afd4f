#pragma once

#include <cstddef>
#include <string>

#include <ros/node_handle.h>

#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/planning/planner_settings.h"
#include "tracked_planner/terrain/map_limits.h"
#include "tracked_planner/traversability/settings.h"

namespace tracked_planner::ros_layer {

/// @brief Everything the planner node is configured with (config/default.yaml).
struct PlannerNodeParams {
  std::string map_frame = "map";          ///< frame of maps, goals and paths
  std::string robot_frame = "base_link";  ///< tf frame of the chassis (the start pose)
  double tf_timeout = 0.5;                ///< s to wait for a transform
  double tf_max_age = 2.0;        ///< s a (non-static) robot pose may be old; 0 accepts any age
  terrain::MapLimits map_limits;  ///< max_map_bytes, max_map_nodes, max_map_columns
  std::size_t max_marker_motions = 50000;    ///< expanded motions drawn (evenly subsampled)
  std::size_t max_marker_vertices = 200000;  ///< traversability vertices drawn (subsampled)
  /// Plan to the goal pose's heading too (within the planner's goal_yaw_tolerance_deg); false:
  /// the goal is a position and its orientation is ignored.
  bool use_goal_heading = false;
  /// Condition every received map as sensor maps are (terrain::conditionMap); false: as sent.
  bool condition_map = true;
  /// Speed of the planned motion's playback on ~planned_joint_states / ~planned_robot
  /// (1: real time); 0 plays nothing.
  double playback_rate = 1.0;
  double playback_step = 0.1;  ///< s of plan time between played-back samples (> 0)
  physics::RobotConfig robot;  ///< from `robot_config`
  traversability::TraversabilitySettings traversability;  ///< from `traversability_config`
  planning::PlannerSettings planner;  ///< `planner_config`, then the per-key overrides
};

/// @brief Reads and validates every parameter of the planner node from its private handle.
///
/// The files `robot_config`, `planner_config` and `traversability_config` give the core
/// settings; `planner`, `controls_per_step`, `time_limit`, `seed`, `goal_radius`, `model` and
/// `max_tree_states` override single planner keys. Throws Error(kInvalidInput) naming the parameter
/// on a missing file, a wrong type or a bad value, so the node fails at start-up, not mid-plan.
PlannerNodeParams loadPlannerNodeParams(const ros::NodeHandle& pnh);

/// @brief Parameters of the map publisher node.
struct MapPublisherParams {
  std::string map = "builtin:rescue";  ///< file (.bt/.ot/.pcd/.ply/.stl) or builtin:NAME
  double resolution = 0.05;            ///< m, for builtin worlds, clouds and meshes
  std::string frame_id = "map";
  double rate = 1.0;              ///< Hz of republishing; 0 publishes once (the topic is latched)
  bool binary = true;             ///< binary (free/occupied) or full octomap stream
  bool publish_robot_tf = false;  ///< static tf frame_id -> robot_frame at the start pose
  std::string robot_frame = "base_link";
  double ground_offset = 0.0;  ///< m from the ground contact up to robot_frame (robot_config)
  bool has_start = false;      ///< start_x/start_y/start_z/start_yaw were given
  double start_x = 0.0, start_y = 0.0, start_z = 0.0, start_yaw = 0.0;
};

/// @brief Reads and validates the map publisher's parameters (same rules as above).
MapPublisherParams loadMapPublisherParams(const ros::NodeHandle& pnh);

}  // namespace tracked_planner::ros_layer
