#pragma once

#include <string>
#include <vector>

#include <ros/time.h>
#include <sensor_msgs/JointState.h>
#include <Eigen/Geometry>

#include "tracked_planner/planning/plan_types.h"

namespace tracked_planner::ros_layer {

/// @brief The robot's movable URDF joints: the flippers in [fl, fr, rl, rr] order (empty for a
/// robot without flippers) and the others (wheels), which the planned motion holds at 0.
struct RobotJoints {
  std::vector<std::string> flippers;
  std::vector<std::string> others;
};

/// @brief Reads the joints from URDF text: a flipper is a joint whose child link's name holds
/// `flipper`, front where its origin's x > 0, left where y > 0 (the physics' convention).
/// Throws Error(kInvalidInput) for text that does not parse or flippers that are not four.
RobotJoints robotJointsFromUrdf(const std::string& urdf_xml);

/// @brief The shipped URDF's flipper joint names, for a node without `robot_description`.
RobotJoints defaultRobotJoints(bool has_flippers);

/// @brief The planned robot at one instant of the plan.
struct MotionSample {
  double t = 0.0;                                          ///< s since the plan's start
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< base_link in the map frame
  std::vector<double> flippers;  ///< measured angles [fl, fr, rl, rr]; empty without flippers
};

/// @brief The planned motion every `dt` s from 0 to the path's end (which is always a sample).
///
/// The pose follows the validated re-simulation (one pose a propagation step) when the plan
/// validated, else the planned states, interpolated between them (position linear, rotation
/// slerp); flipper angles are interpolated linearly between the states' measured angles.
/// Empty for an empty path; dt <= 0 gives the states' own times.
std::vector<MotionSample> sampleMotion(const planning::PlanResult& result, double dt);

/// @brief A sample as a JointState: the flippers at their angles, every other joint at 0.
/// Names the flippers only when the sample has angles and `joints` has four flippers.
sensor_msgs::JointState jointStateMessage(const MotionSample& sample, const RobotJoints& joints,
                                          const ros::Time& stamp);

/// @brief The flipper commands of a plan, one entry per control as in the response's `left`,
/// `right`, `durations`; all empty for a robot without flippers.
struct FlipperCommands {
  std::vector<double> front;    ///< front pair's target (mean of fl, fr), rad
  std::vector<double> rear;     ///< rear pair's target (mean of rl, rr), rad
  std::vector<double> targets;  ///< [fl, fr, rl, rr] per control, flattened (4 per control)
  /// Measured angles at every planned state (the controls' starts and the last state),
  /// stamped start + t, named by `joints.flippers`.
  std::vector<sensor_msgs::JointState> states;
};

/// @brief The response's flipper fields for `result`'s path (see FlipperCommands).
FlipperCommands flipperCommands(const planning::PlanResult& result, const RobotJoints& joints,
                                const ros::Time& start);

}  // namespace tracked_planner::ros_layer
