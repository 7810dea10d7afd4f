#pragma once

#include <Eigen/Geometry>

namespace tracked_planner::planning {

/// @brief Predicts where a track command takes the robot, without simulating it: a unicycle in
/// the chassis plane whose speed and turn rate are the commanded ones times gains fitted to
/// the motions simulated so far (least squares, starting from the ideal skid-steer gains of
/// 1). The lazy ranking (CandidateRanker) simulates candidates in the order of their
/// predicted h, so a prediction only has to order candidates, not replace the physics.
class MotionPredictor {
 public:
  /// @brief A predictor for tracks `track_separation` m apart (centre to centre, > 0).
  explicit MotionPredictor(double track_separation);

  /// @brief The ground contact point after `seconds` of (left, right) m/s from a state whose
  /// chassis pose is `chassis` and whose contact point is `contact`.
  Eigen::Vector3d predict(const Eigen::Isometry3d& chassis, const Eigen::Vector3d& contact,
                          double left, double right, double seconds) const;

  /// @brief Fits the gains to a simulated motion from (`chassis_from`, `contact_from`) to
  /// (`chassis_to`, `contact_to`) under (left, right) for `seconds`.
  void observe(const Eigen::Isometry3d& chassis_from, const Eigen::Vector3d& contact_from,
               const Eigen::Isometry3d& chassis_to, const Eigen::Vector3d& contact_to, double left,
               double right, double seconds);

  /// @brief Fitted ratio of the simulated to the commanded forward speed.
  double speedGain() const { return speed_xy_ / speed_xx_; }
  /// @brief Fitted ratio of the simulated to the ideal turn rate (right - left) / separation.
  double turnGain() const { return turn_xy_ / turn_xx_; }

 private:
  /// Displacement in the chassis plane after `seconds` at `speed` m/s and `rate` rad/s.
  static Eigen::Vector2d arc(double speed, double rate, double seconds);

  double separation_;
  // Least-squares sums (sum of x * y and of x * x) of the simulated against the commanded
  // quantity, each started with one metre (radian) of the ideal gain 1 as a prior, so that the
  // first fits cannot swing far on a single stalled motion.
  double speed_xy_ = 1.0, speed_xx_ = 1.0;
  double turn_xy_ = 1.0, turn_xx_ = 1.0;
};

}  // namespace tracked_planner::planning
