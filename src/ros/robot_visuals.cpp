#include "tracked_planner/ros/robot_visuals.h"

#include <functional>

#include <tf2_eigen/tf2_eigen.h>
#include <urdf_parser/urdf_parser.h>

#include "tracked_planner/common/status.h"

namespace tracked_planner::ros_layer {
namespace {

Eigen::Isometry3d isometry(const urdf::Pose& p) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  out.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                     .normalized()
                     .toRotationMatrix();
  return out;
}

}  // namespace

RobotVisuals::RobotVisuals(const std::string& urdf_xml) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model || !model->getRoot()) {
    throw Error(Status::kInvalidInput, "robot_description is not a valid URDF");
  }
  // Depth first from the root, so a link's parent always comes first.
  std::function<void(const urdf::LinkConstSharedPtr&, int)> add =
      [&](const urdf::LinkConstSharedPtr& link, int parent) {
        Link l;
        l.parent = parent;
        if (const auto& j = link->parent_joint) {
          l.joint = j->name;
          l.joint_type = j->type;
          l.origin = isometry(j->parent_to_joint_origin_transform);
          const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
          if (axis.norm() > 0.0) l.axis = axis.normalized();
        }
        const int index = static_cast<int>(links_.size());
        links_.push_back(l);
        for (const auto& v : link->visual_array) {
          if (!v || !v->geometry) continue;
          Visual out;
          out.link = index;
          out.origin = isometry(v->origin);
          const urdf::Geometry& g = *v->geometry;
          if (g.type == urdf::Geometry::BOX) {
            const auto& s = dynamic_cast<const urdf::Box&>(g).dim;
            out.type = visualization_msgs::Marker::CUBE;
            out.scale = Eigen::Vector3d(s.x, s.y, s.z);
          } else if (g.type == urdf::Geometry::CYLINDER) {
            const auto& c = dynamic_cast<const urdf::Cylinder&>(g);
            out.type = visualization_msgs::Marker::CYLINDER;
            out.scale = Eigen::Vector3d(2.0 * c.radius, 2.0 * c.radius, c.length);
          } else if (g.type == urdf::Geometry::SPHERE) {
            const double d = 2.0 * dynamic_cast<const urdf::Sphere&>(g).radius;
            out.type = visualization_msgs::Marker::SPHERE;
            out.scale = Eigen::Vector3d(d, d, d);
          } else {
            continue;  // meshes: not drawn
          }
          if (v->material) {
            const auto& c = v->material->color;
            out.r = c.r;
            out.g = c.g;
            out.b = c.b;
            out.a = c.a;
          }
          visuals_.push_back(out);
        }
        for (const auto& child : link->child_links)
          add(child, index);
      };
  add(model->getRoot(), -1);
}

visualization_msgs::MarkerArray RobotVisuals::markers(
    const Eigen::Isometry3d& base, const std::map<std::string, double>& positions,
    const std::string& frame, const std::string& ns) const {
  std::vector<Eigen::Isometry3d> poses(links_.size(), base);
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const Link& l = links_[i];
    if (l.parent < 0) continue;
    const auto it = positions.find(l.joint);
    const double q = it == positions.end() ? 0.0 : it->second;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (l.joint_type == urdf::Joint::REVOLUTE || l.joint_type == urdf::Joint::CONTINUOUS) {
      motion.linear() = Eigen::AngleAxisd(q, l.axis).toRotationMatrix();
    } else if (l.joint_type == urdf::Joint::PRISMATIC) {
      motion.translation() = q * l.axis;
    }
    poses[i] = poses[static_cast<std::size_t>(l.parent)] * l.origin * motion;
  }
  visualization_msgs::MarkerArray array;
  const ros::Time now = ros::Time::now();
  for (std::size_t i = 0; i < visuals_.size(); ++i) {
    const Visual& v = visuals_[i];
    visualization_msgs::Marker m;
    m.header.frame_id = frame;
    m.header.stamp = now;
    m.ns = ns;
    m.id = static_cast<int>(i);
    m.type = v.type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose = tf2::toMsg(poses[static_cast<std::size_t>(v.link)] * v.origin);
    m.scale.x = v.scale.x();
    m.scale.y = v.scale.y();
    m.scale.z = v.scale.z();
    m.color.r = v.r;
    m.color.g = v.g;
    m.color.b = v.b;
    m.color.a = v.a;
    array.markers.push_back(m);
  }
  return array;
}

}  // namespace tracked_planner::ros_layer
