#include "tracked_planner/ros/motion_playback.h"

#include <chrono>
#include <map>

namespace tracked_planner::ros_layer {

MotionPlayback::MotionPlayback(ros::NodeHandle pnh, RobotJoints joints,
                               std::unique_ptr<RobotVisuals> visuals, std::string frame,
                               double rate)
    : joints_(std::move(joints)),
      visuals_(std::move(visuals)),
      frame_(std::move(frame)),
      rate_(rate) {
  joint_pub_ = pnh.advertise<sensor_msgs::JointState>("planned_joint_states", 100);
  // Latched: an rviz started after the playback still shows the robot at the path's end.
  if (visuals_)
    robot_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("planned_robot", 1, true);
}

MotionPlayback::~MotionPlayback() {
  stop();
}

void MotionPlayback::stop() {
  std::thread old;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++generation_;
    old.swap(thread_);
  }
  wake_.notify_all();
  if (old.joinable()) old.join();
}

void MotionPlayback::play(std::vector<MotionSample> samples) {
  stop();
  if (samples.empty() || rate_ <= 0.0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  thread_ = std::thread(&MotionPlayback::run, this, std::move(samples), generation_);
}

void MotionPlayback::run(std::vector<MotionSample> samples, unsigned generation) {
  const auto start = std::chrono::steady_clock::now();
  const ros::Time stamp0 = ros::Time::now();
  for (const MotionSample& s : samples) {
    const double offset = s.t / rate_;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(offset));
      if (wake_.wait_until(lock, due, [&] { return generation_ != generation; })) return;
    }
    if (!ros::ok()) return;
    const ros::Time stamp = stamp0 + ros::Duration(offset);
    joint_pub_.publish(jointStateMessage(s, joints_, stamp));
    // The last pose always goes out, so the latched topic ends at the path's end.
    if (visuals_ && (robot_pub_.getNumSubscribers() > 0 || &s == &samples.back())) {
      std::map<std::string, double> positions;
      for (std::size_t k = 0; k < s.flippers.size() && k < joints_.flippers.size(); ++k)
        positions[joints_.flippers[k]] = s.flippers[k];
      robot_pub_.publish(visuals_->markers(s.pose, positions, frame_, "planned_robot"));
    }
  }
}

}  // namespace tracked_planner::ros_layer
