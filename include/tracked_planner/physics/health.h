#pragma once

namespace tracked_planner::physics {

/// @brief Physical bounds: Health::exploding and the chain checks of Health.
struct HealthLimits {
  double max_linear_speed = 15.0;  ///< m/s
  /// rad/s, wheels excluded. A link wraps a wheel at v/r (12.5 rad/s at full speed) and whips
  /// several times faster when struck by rubble; 20x the wrap rate is a body blowing up.
  double max_angular_speed = 250.0;
  /// m: a link this far off its track plane is not held by the planar rows (they hold ~2 mm).
  double max_planar_error = 0.01;
  /// m: a hinge opened by about one link pitch means the chain loop is coming apart (the rubble
  /// stability test's bound). Not part of Health::exploding; the planner checks it separately.
  double max_hinge_error = 0.05;
};

/// @brief Validity signals of the current simulation state, for the planner's checker.
struct Health {
  bool chassis_contact = false;    ///< The chassis touched the terrain in the last step.
  bool wheel_contact = false;      ///< A wheel rim touched the terrain in the last step.
  double roll = 0.0;               ///< Chassis roll (rad).
  double pitch = 0.0;              ///< Chassis pitch (rad).
  bool non_finite = false;         ///< Some body state is NaN or infinite.
  bool exploding = false;          ///< Some body moves faster than the physical bound.
  double max_linear_speed = 0.0;   ///< Fastest body (m/s).
  double max_angular_speed = 0.0;  ///< Fastest spinning body (rad/s), wheels excluded.
  double max_planar_error = 0.0;   ///< Largest element distance from its track plane (m).
  double max_planar_angle = 0.0;   ///< Largest element tilt out of its track plane (rad).
  double max_hinge_error = 0.0;    ///< Largest separation of a hinge's two anchors (m).
  bool flipper_at_limit = false;   ///< A flipper stands at (within 0.01 rad of) a joint stop.
  bool flipper_saturated = false;  ///< A flipper servo applied its full torque (not at a stop).

  /// @brief No NaN and no exploding velocity.
  bool stable() const { return !non_finite && !exploding; }
  /// @brief A track element is farther off its track plane than `limits` allow.
  bool planarBroken(const HealthLimits& limits) const {
    return max_planar_error > limits.max_planar_error;
  }
  /// @brief A chain hinge is open wider than `limits` allow.
  bool hingeBroken(const HealthLimits& limits) const {
    return max_hinge_error > limits.max_hinge_error;
  }
};

}  // namespace tracked_planner::physics
