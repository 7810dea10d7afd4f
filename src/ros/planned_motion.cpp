#include "tracked_planner/ros/planned_motion.h"

#include <algorithm>
#include <cmath>

#include <urdf_parser/urdf_parser.h>

#include "tracked_planner/common/status.h"

namespace tracked_planner::ros_layer {
namespace {

// Index of the last time <= t in sorted `times` (0 before the first).
std::size_t segmentOf(const std::vector<double>& times, double t) {
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  return it == times.begin() ? 0 : static_cast<std::size_t>(it - times.begin()) - 1;
}

Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = (1.0 - s) * a.translation() + s * b.translation();
  out.linear() =
      Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return out;
}

// Poses at `times` (sorted), interpolated at t.
struct PoseTrack {
  std::vector<double> times;
  std::vector<Eigen::Isometry3d> poses;

  Eigen::Isometry3d at(double t) const {
    const std::size_t i = segmentOf(times, t);
    if (i + 1 >= times.size()) return poses.back();
    const double span = times[i + 1] - times[i];
    const double s = span > 0.0 ? std::clamp((t - times[i]) / span, 0.0, 1.0) : 1.0;
    return interpolate(poses[i], poses[i + 1], s);
  }
};

std::vector<double> flippersAt(const std::vector<planning::PathPoint>& path,
                               const std::vector<double>& times, double t) {
  if (path.front().flippers.size() != 4) return {};
  const std::size_t i = segmentOf(times, t);
  if (i + 1 >= path.size() || path[i + 1].flippers.size() != 4) return path[i].flippers;
  const double span = times[i + 1] - times[i];
  const double s = span > 0.0 ? std::clamp((t - times[i]) / span, 0.0, 1.0) : 1.0;
  std::vector<double> out(4);
  for (int k = 0; k < 4; ++k) {
    out[k] = (1.0 - s) * path[i].flippers[k] + s * path[i + 1].flippers[k];
  }
  return out;
}

}  // namespace

RobotJoints robotJointsFromUrdf(const std::string& urdf_xml) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model) throw Error(Status::kInvalidInput, "robot_description is not a valid URDF");
  RobotJoints joints;
  std::vector<std::string> flippers(4);
  int found = 0;
  for (const auto& kv : model->joints_) {
    const urdf::Joint& j = *kv.second;
    if (j.type == urdf::Joint::FIXED || j.type == urdf::Joint::UNKNOWN) continue;
    if (j.child_link_name.find("flipper") == std::string::npos) {
      joints.others.push_back(j.name);
      continue;
    }
    const urdf::Vector3& o = j.parent_to_joint_origin_transform.position;
    const int index = (o.x > 0.0 ? 0 : 2) + (o.y > 0.0 ? 0 : 1);
    if (!flippers[index].empty()) {
      throw Error(Status::kInvalidInput, "robot_description: flippers " + flippers[index] +
                                             " and " + j.name + " sit at the same corner");
    }
    flippers[index] = j.name;
    ++found;
  }
  if (found != 0 && found != 4) {
    throw Error(Status::kInvalidInput, "robot_description has " + std::to_string(found) +
                                           " flipper joints, needs four or none");
  }
  if (found == 4) joints.flippers = flippers;
  std::sort(joints.others.begin(), joints.others.end());
  return joints;
}

RobotJoints defaultRobotJoints(bool has_flippers) {
  RobotJoints joints;
  if (has_flippers) {
    joints.flippers = {"front_left_flipper_joint", "front_right_flipper_joint",
                       "rear_left_flipper_joint", "rear_right_flipper_joint"};
  }
  return joints;
}

std::vector<MotionSample> sampleMotion(const planning::PlanResult& result, double dt) {
  const auto& path = result.path;
  if (path.empty()) return {};
  std::vector<double> state_times;
  for (const auto& p : path)
    state_times.push_back(p.t);

  PoseTrack track;
  if (result.validated && result.trajectory.size() > path.size()) {
    // The re-simulation, one pose a propagation step (as ~path shows it).
    for (std::size_t i = 0; i < result.trajectory.size(); ++i) {
      track.times.push_back(static_cast<double>(i) * result.settings.propagation_step);
      track.poses.push_back(result.trajectory[i]);
    }
  } else {
    track.times = state_times;
    for (const auto& p : path)
      track.poses.push_back(p.pose);
  }

  std::vector<double> times;
  const double end = path.back().t;
  if (dt > 0.0) {
    for (std::size_t k = 0; static_cast<double>(k) * dt < end - 1e-9; ++k)
      times.push_back(static_cast<double>(k) * dt);
    times.push_back(end);
  } else {
    times = state_times;
  }
  std::vector<MotionSample> samples;
  samples.reserve(times.size());
  for (double t : times) {
    MotionSample s;
    s.t = t;
    s.pose = track.at(t);
    s.flippers = flippersAt(path, state_times, t);
    samples.push_back(std::move(s));
  }
  return samples;
}

sensor_msgs::JointState jointStateMessage(const MotionSample& sample, const RobotJoints& joints,
                                          const ros::Time& stamp) {
  sensor_msgs::JointState msg;
  msg.header.stamp = stamp;
  if (sample.flippers.size() == 4 && joints.flippers.size() == 4) {
    for (int k = 0; k < 4; ++k) {
      msg.name.push_back(joints.flippers[k]);
      msg.position.push_back(sample.flippers[k]);
    }
  }
  for (const auto& name : joints.others) {
    msg.name.push_back(name);
    msg.position.push_back(0.0);
  }
  return msg;
}

FlipperCommands flipperCommands(const planning::PlanResult& result, const RobotJoints& joints,
                                const ros::Time& start) {
  FlipperCommands c;
  for (const auto& p : result.path) {
    const auto& f = p.flipper_targets;
    if (p.duration > 0.0 && f.size() == 4) {  // the last state carries no control
      c.front.push_back(0.5 * (f[0] + f[1]));
      c.rear.push_back(0.5 * (f[2] + f[3]));
      c.targets.insert(c.targets.end(), f.begin(), f.end());
    }
    if (p.flippers.size() == 4 && joints.flippers.size() == 4) {
      sensor_msgs::JointState s;
      s.header.stamp = start + ros::Duration(p.t);
      s.name = joints.flippers;
      s.position = p.flippers;
      c.states.push_back(std::move(s));
    }
  }
  return c;
}

}  // namespace tracked_planner::ros_layer
