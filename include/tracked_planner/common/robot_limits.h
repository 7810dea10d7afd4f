#pragma once

namespace tracked_planner {

/// @brief What the terrain graph needs to know about the robot: its size and what it can
/// drive over. Part of the robot description (physics::RobotConfig, the robot YAML's
/// `limits:` with the URDF), copied into the graph's settings by
/// traversability::withRobotLimits().
///
/// Lengths in metres, angles in degrees. The in-class defaults are the flipper-less robot
/// (config/robot_flipperless.yaml), on which the graph's tuning was measured.
struct RobotLimits {
  /// @brief Steepest smooth terrain (normal tilt of the fitted plane) the robot drives on.
  double max_slope_deg = 35.0;
  /// @brief Steepest stepped terrain (a tilted plane with step edges within half the
  /// footprint width: a flight of stairs) it climbs; at most max_slope_deg.
  double max_stairs_slope_deg = 28.0;
  /// @brief Highest step it climbs (or descends) between neighbouring surface points.
  double max_step = 0.2;
  /// @brief Longest graph edge over columns without surface on its level (a gap, a trench,
  /// a scan hole): the robot drives across a gap this long less one voxel.
  double max_gap = 0.4;
  /// @brief Free height the body needs above the contact surface.
  double min_clearance = 0.5;
  /// @brief Footprint length (along the tracks).
  double footprint_length = 0.6;
  /// @brief Footprint width (across the tracks); half of it is the hard obstacle inflation.
  double footprint_width = 0.5;
  /// @brief Height of the chassis' underside above the grouser tips: terrain standing higher
  /// (and higher than half of max_step) above the robot-size plane under the chassis would
  /// carry the robot on its belly. 0: no underbody check.
  double underbody_clearance = 0.0;
  /// @brief Horizontal radius of the chassis' underside around the centre (half its diagonal).
  double underbody_radius = 0.0;
  /// @brief The chassis underside's length (along the tracks) and width: a bump under it blocks
  /// the headings whose rectangle covers it, not the point. Both 0: the disc of
  /// underbody_radius blocks the point at every heading.
  double underbody_length = 0.0;
  double underbody_width = 0.0;
};

/// @brief Throws Error(kInvalidInput) "<origin>: limits.<key> ..." naming the first bad value
/// (non-finite, out of range, or inconsistent: max_step below min_clearance, width not above
/// length, stairs slope not above the smooth one).
void validate(const RobotLimits& limits, const char* origin = "robot limits");

}  // namespace tracked_planner
