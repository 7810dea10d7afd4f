#include "tracked_planner/planning/motion_predictor.h"

#include <cmath>
#include <stdexcept>

namespace tracked_planner::planning {

MotionPredictor::MotionPredictor(double track_separation) : separation_(track_separation) {
  if (!(track_separation > 0.0)) throw std::invalid_argument("track separation must be > 0");
}

Eigen::Vector2d MotionPredictor::arc(double speed, double rate, double seconds) {
  const double turn = rate * seconds;
  if (std::abs(turn) < 1e-6) return {speed * seconds, 0.0};
  const double radius = speed / rate;
  return {radius * std::sin(turn), radius * (1.0 - std::cos(turn))};
}

Eigen::Vector3d MotionPredictor::predict(const Eigen::Isometry3d& chassis,
                                         const Eigen::Vector3d& contact, double left, double right,
                                         double seconds) const {
  const Eigen::Vector2d d =
      arc(0.5 * (left + right) * speedGain(), (right - left) / separation_ * turnGain(), seconds);
  // Along the chassis plane, so a motion on a slope or a flight of stairs rises with it.
  return contact + chassis.linear() * Eigen::Vector3d(d.x(), d.y(), 0.0);
}

void MotionPredictor::observe(const Eigen::Isometry3d& chassis_from,
                              const Eigen::Vector3d& contact_from,
                              const Eigen::Isometry3d& chassis_to,
                              const Eigen::Vector3d& contact_to, double left, double right,
                              double seconds) {
  // The turn: the new heading seen in the old chassis plane.
  const Eigen::Vector3d heading = chassis_from.linear().transpose() * chassis_to.linear().col(0);
  const double turned = std::atan2(heading.y(), heading.x());
  const double ideal_turn = (right - left) / separation_ * seconds;
  turn_xy_ += ideal_turn * turned;
  turn_xx_ += ideal_turn * ideal_turn;
  // The distance: the chord travelled against the chord the fitted turn predicts at speed 1.
  const Eigen::Vector3d moved = chassis_from.linear().transpose() * (contact_to - contact_from);
  const double chord = Eigen::Vector2d(moved.x(), moved.y()).norm();
  const Eigen::Vector2d unit =
      arc(0.5 * (left + right), ideal_turn / seconds * turnGain(), seconds);
  const double ideal_chord = unit.norm();
  // A motion backwards travels a positive chord too: count it against a positive ideal.
  speed_xy_ += ideal_chord * chord;
  speed_xx_ += ideal_chord * ideal_chord;
}

}  // namespace tracked_planner::planning
