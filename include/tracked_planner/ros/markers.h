#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nav_msgs/Path.h>
#include <octomap/OcTree.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include "tracked_planner/physics/vehicle_params.h"
#include "tracked_planner/planning/plan_types.h"
#include "tracked_planner/traversability/heuristic.h"

namespace tracked_planner::ros_layer {

/// @brief Colour for a cost-to-go `h` relative to `h_max`: green at the goal to red far away,
/// grey where h is unknown or unreachable.
std_msgs::ColorRGBA costColour(double h, double h_max);

/// @brief The plan as a nav_msgs/Path: the re-simulated trajectory when the plan validated
/// (dense, one pose a propagation step), else the planned states; stamps are start + t.
nav_msgs::Path pathMessage(const planning::PlanResult& result, const std::string& frame,
                           const ros::Time& start);

/// @brief The search tree as one LINE_LIST, each motion coloured by the cost-to-go at its end.
/// At most `max_motions` motions, evenly subsampled.
visualization_msgs::MarkerArray motionMarkers(const std::vector<planning::ExpandedMotion>& motions,
                                              const std::string& frame, std::size_t max_motions);

/// @brief Graph vertices as a CUBE_LIST coloured by `heuristic`'s labels (unreachable grey).
visualization_msgs::MarkerArray traversabilityMarkers(const traversability::Heuristic& heuristic,
                                                      double resolution, const std::string& frame,
                                                      std::size_t max_vertices);

/// @brief The robot's footprint (track span x chassis length boxes) at every planned state.
visualization_msgs::MarkerArray robotPathMarkers(const planning::PlanResult& result,
                                                 const physics::VehicleParams& vehicle,
                                                 const std::string& frame);

/// @brief The map's occupied leaves as CUBE_LISTs (one per leaf size) shaded by height, like
/// octomap_server's occupied_cells_vis_array (Debian has no octomap rviz plugin).
visualization_msgs::MarkerArray occupiedCellMarkers(const octomap::OcTree& tree,
                                                    const std::string& frame);

}  // namespace tracked_planner::ros_layer
