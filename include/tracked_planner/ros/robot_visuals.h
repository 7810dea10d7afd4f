#pragma once

#include <map>
#include <string>
#include <vector>

#include <visualization_msgs/MarkerArray.h>
#include <Eigen/Geometry>

namespace tracked_planner::ros_layer {

/// @brief A URDF's visual geometry, posed as markers for any base pose and joint angles.
///
/// Draws the planned robot without tf: the real robot's tree (map -> base_link -> ...) stays
/// the only one, so the node never competes with it. Boxes, cylinders and spheres become
/// markers; meshes are skipped.
class RobotVisuals {
 public:
  /// @brief Parses URDF text; throws Error(kInvalidInput) when it does not parse.
  explicit RobotVisuals(const std::string& urdf_xml);

  /// @brief Every visual with the root link at `base` (in `frame`) and the movable joints at
  /// `positions` (rad or m by name; a missing joint is at 0). Ids are stable per visual, so
  /// each array replaces the previous one under `ns`.
  visualization_msgs::MarkerArray markers(const Eigen::Isometry3d& base,
                                          const std::map<std::string, double>& positions,
                                          const std::string& frame, const std::string& ns) const;

  /// @brief Number of drawable visuals.
  std::size_t size() const { return visuals_.size(); }

 private:
  struct Link {
    int parent = -1;  // index into links_, -1 for the root
    std::string joint;
    int joint_type = 0;  // urdf::Joint type
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  };
  struct Visual {
    int link = 0;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    int type = 0;  // visualization_msgs::Marker type
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    float r = 0.5F, g = 0.5F, b = 0.5F, a = 1.0F;
  };
  std::vector<Link> links_;  // parents before children
  std::vector<Visual> visuals_;
};

}  // namespace tracked_planner::ros_layer
