#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <ros/ros.h>

#include "tracked_planner/ros/planned_motion.h"
#include "tracked_planner/ros/robot_visuals.h"

namespace tracked_planner::ros_layer {

/// @brief Plays a planned motion back on `~planned_joint_states` (sensor_msgs/JointState) and
/// `~planned_robot` (the URDF's visuals posed along the path, visualization_msgs/MarkerArray).
///
/// Sample k (plan time t_k) goes out at start + t_k / rate, stamped with that time, so at
/// rate 1 the stamps are the wall clock and a consumer recovers t_k as (stamp - first stamp)
/// x rate. A new play() replaces the running playback; the markers stay at the last pose.
class MotionPlayback {
 public:
  /// @brief Advertises both topics on `pnh`; `visuals` may be null (no `~planned_robot`).
  MotionPlayback(ros::NodeHandle pnh, RobotJoints joints, std::unique_ptr<RobotVisuals> visuals,
                 std::string frame, double rate);
  ~MotionPlayback();

  MotionPlayback(const MotionPlayback&) = delete;
  MotionPlayback& operator=(const MotionPlayback&) = delete;

  /// @brief Starts playing `samples` (sorted by t) on a thread of its own.
  void play(std::vector<MotionSample> samples);

  /// @brief Stops the running playback and waits for its thread.
  void stop();

 private:
  void run(std::vector<MotionSample> samples, unsigned generation);

  RobotJoints joints_;
  std::unique_ptr<RobotVisuals> visuals_;
  std::string frame_;
  double rate_;
  ros::Publisher joint_pub_;
  ros::Publisher robot_pub_;

  std::mutex mutex_;  // guards generation_ and thread_
  std::condition_variable wake_;
  unsigned generation_ = 0;  // bumped by play() and stop(): a thread of an older one ends
  std::thread thread_;
};

}  // namespace tracked_planner::ros_layer
