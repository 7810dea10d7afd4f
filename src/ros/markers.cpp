#include "tracked_planner/ros/markers.h"

#include <algorithm>
#include <cmath>

#include <tf2_eigen/tf2_eigen.h>

namespace tracked_planner::ros_layer {
namespace {

std_msgs::ColorRGBA rgba(float r, float g, float b, float a) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

geometry_msgs::Point point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

visualization_msgs::Marker marker(const std::string& frame, const std::string& ns, int id,
                                  int type) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = ros::Time::now();
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.color = rgba(1, 1, 1, 1);
  return m;
}

// Clears what an earlier, longer array drew, so every array stands alone.
visualization_msgs::Marker deleteAll(const std::string& frame) {
  visualization_msgs::Marker m = marker(frame, "", 0, visualization_msgs::Marker::CUBE);
  m.action = visualization_msgs::Marker::DELETEALL;
  return m;
}

double maxFinite(const std::vector<double>& values) {
  double h_max = 0.0;
  for (double h : values) {
    if (std::isfinite(h)) h_max = std::max(h_max, h);
  }
  return h_max;
}

std::size_t strideFor(std::size_t count, std::size_t max_count) {
  return std::max<std::size_t>(1, (count + max_count - 1) / std::max<std::size_t>(1, max_count));
}

}  // namespace

std_msgs::ColorRGBA costColour(double h, double h_max) {
  if (!std::isfinite(h)) return rgba(0.5F, 0.5F, 0.5F, 0.6F);
  const double t = h_max > 0.0 ? std::clamp(h / h_max, 0.0, 1.0) : 0.0;
  return rgba(static_cast<float>(std::min(1.0, 2.0 * t)),
              static_cast<float>(std::min(1.0, 2.0 * (1.0 - t))), 0.1F, 1.0F);
}

nav_msgs::Path pathMessage(const planning::PlanResult& result, const std::string& frame,
                           const ros::Time& start) {
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = start;
  auto add = [&](const Eigen::Isometry3d& pose, double t) {
    geometry_msgs::PoseStamped p;
    p.header.frame_id = frame;
    p.header.stamp = start + ros::Duration(t);
    p.pose = tf2::toMsg(pose);
    path.poses.push_back(p);
  };
  if (result.validated && result.trajectory.size() > result.path.size()) {
    const double dt = result.settings.propagation_step;
    for (std::size_t i = 0; i < result.trajectory.size(); ++i) {
      add(result.trajectory[i], static_cast<double>(i) * dt);
    }
  } else {
    for (const auto& p : result.path)
      add(p.pose, p.t);
  }
  return path;
}

visualization_msgs::MarkerArray motionMarkers(const std::vector<planning::ExpandedMotion>& motions,
                                              const std::string& frame, std::size_t max_motions) {
  visualization_msgs::MarkerArray array;
  array.markers.push_back(deleteAll(frame));
  auto m = marker(frame, "expanded_motions", 0, visualization_msgs::Marker::LINE_LIST);
  m.scale.x = 0.02;
  double h_max = 0.0;
  for (const auto& motion : motions) {
    if (std::isfinite(motion.h)) h_max = std::max(h_max, motion.h);
  }
  const std::size_t stride = strideFor(motions.size(), max_motions);
  for (std::size_t i = 0; i < motions.size(); i += stride) {
    const auto& motion = motions[i];
    const auto colour = costColour(motion.h, h_max);
    m.points.push_back(point(motion.from.x(), motion.from.y(), motion.from.z()));
    m.points.push_back(point(motion.to.x(), motion.to.y(), motion.to.z()));
    m.colors.push_back(colour);
    m.colors.push_back(colour);
  }
  if (!m.points.empty()) array.markers.push_back(m);
  return array;
}

visualization_msgs::MarkerArray traversabilityMarkers(const traversability::Heuristic& heuristic,
                                                      double resolution, const std::string& frame,
                                                      std::size_t max_vertices) {
  visualization_msgs::MarkerArray array;
  array.markers.push_back(deleteAll(frame));
  auto m = marker(frame, "traversability", 0, visualization_msgs::Marker::CUBE_LIST);
  m.scale.x = m.scale.y = resolution;
  m.scale.z = 0.2 * resolution;
  const auto& positions = heuristic.graph().positions();
  const auto& labels = heuristic.labels();
  const double h_max = maxFinite(labels);
  const std::size_t stride = strideFor(positions.size(), max_vertices);
  for (std::size_t i = 0; i < positions.size(); i += stride) {
    const auto& p = positions[i];
    m.points.push_back(point(p.x(), p.y(), p.z()));
    m.colors.push_back(costColour(labels[i], h_max));
  }
  if (!m.points.empty()) array.markers.push_back(m);
  return array;
}

visualization_msgs::MarkerArray robotPathMarkers(const planning::PlanResult& result,
                                                 const physics::VehicleParams& vehicle,
                                                 const std::string& frame) {
  visualization_msgs::MarkerArray array;
  array.markers.push_back(deleteAll(frame));
  int id = 0;
  for (const auto& p : result.path) {
    auto m = marker(frame, "robot_path", id++, visualization_msgs::Marker::CUBE);
    // Footprint: the chassis length and the outer track edges, a thin slab at the chassis.
    m.scale.x = vehicle.chassis_length;
    m.scale.y = 2.0 * vehicle.track_y + vehicle.track.width;
    m.scale.z = 0.02;
    m.pose = tf2::toMsg(p.pose);
    m.color = rgba(0.2F, 0.4F, 1.0F, 0.35F);
    array.markers.push_back(m);
  }
  return array;
}

visualization_msgs::MarkerArray occupiedCellMarkers(const octomap::OcTree& tree,
                                                    const std::string& frame) {
  visualization_msgs::MarkerArray array;
  const unsigned depth = tree.getTreeDepth();
  std::vector<visualization_msgs::Marker> by_depth(depth + 1);
  double z0 = 0.0, z1 = 0.0, unused = 0.0;
  tree.getMetricMin(unused, unused, z0);
  tree.getMetricMax(unused, unused, z1);
  const double span = std::max(1e-6, z1 - z0);
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    auto& m = by_depth[it.getDepth()];
    m.points.push_back(point(it.getX(), it.getY(), it.getZ()));
    const float t = static_cast<float>((it.getZ() - z0) / span);
    m.colors.push_back(rgba(0.35F + 0.45F * t, 0.35F + 0.45F * t, 0.45F + 0.4F * t, 1.0F));
  }
  for (unsigned d = 0; d <= depth; ++d) {
    if (by_depth[d].points.empty()) continue;
    auto m =
        marker(frame, "occupied_cells", static_cast<int>(d), visualization_msgs::Marker::CUBE_LIST);
    m.scale.x = m.scale.y = m.scale.z = tree.getNodeSize(d);
    m.points.swap(by_depth[d].points);
    m.colors.swap(by_depth[d].colors);
    array.markers.push_back(std::move(m));
  }
  return array;
}

}  // namespace tracked_planner::ros_layer
