#pragma once

#include <string>
#include <vector>

namespace tracked_planner::physics {

/// @brief What a wheel does in a track.
enum class WheelRole { kSprocket, kIdler, kRoadWheel };

/// @brief One wheel of a track, in the chassis (base_link) frame; the same on both sides.
struct WheelParams {
  WheelRole role = WheelRole::kRoadWheel;
  double x = 0.0;        ///< Axle position along the chassis (m).
  double z = 0.0;        ///< Axle height relative to base_link (m).
  double radius = 0.08;  ///< Wheel radius (m); the chain's inner face wraps it.
  double mass = 1.5;     ///< Mass (kg).
};

/// @brief Track parameters (config/robot.yaml `track:`).
struct TrackParams {
  int element_count = 40;            ///< Chain elements per track.
  double element_length = 0.0;       ///< Plate length along the track (m); 0 = 95 % of the pitch.
  double element_thickness = 0.015;  ///< Plate thickness (m).
  double grouser_height = 0.02;      ///< Grouser height above the plate (m).
  double grouser_thickness = 0.008;  ///< Grouser length along the track (m).
  double width = 0.12;               ///< Track width (m).
  double element_mass = 0.6;         ///< Mass of one element with its grouser (kg).
  double track_body_mass = 2.0;      ///< Mass of the side frame carrying the wheels (kg).
  double max_speed = 1.0;            ///< Motor speed limit (m/s); commands are clamped to it.
  double max_torque = 60.0;          ///< Sprocket motor torque limit (N m).
  double max_acceleration = 2.0;  ///< Drive controller ramp of the track speed (m/s^2); 0 = none.
  double max_backbend = 0.15;     ///< Largest backward bend between two links (rad).
  double tension = 600.0;         ///< Chain pretension set by the idler's tensioner spring (N).
  /// Tensioner spring along the idler's travel (N/m); 0 makes it a constant-force tensioner
  /// (the pretension pushes the idler out, stops at its built position and tensioner_travel
  /// further out).
  double tensioner_stiffness = 5e4;
  double tensioner_travel = 0.05;    ///< Constant-force tensioner: the idler's outward travel (m).
  double tensioner_damping = 500.0;  ///< Tensioner damping (N s/m).
  /// Spring tensioner: a stop at the idler's built position, so loads from the ground push it
  /// no further in (a unilateral row between idler and carrier while it is inside).
  bool tensioner_inner_stop = false;
  /// Chain model: gap between a wheel's contact cylinder and the plates wrapped round it (m).
  /// Negative overlaps them: contacts correct only penetration past the world's surface_layer,
  /// so -surface_layer seats the links on their pitch line instead of that much inside it.
  double wheel_clearance = 5e-4;
};

/// @brief Which main axle a flipper pair turns about.
enum class FlipperEnd { kFront = 0, kRear = 1 };

/// @brief One flipper pair (front or rear) in base_link at flipper angle 0, mirrored to the
/// right side (from the URDF).
///
/// Angle convention: 0 puts the flipper's bottom run in line with the main track's, pointing
/// away from the body; a positive angle raises the tip (front and rear alike).
struct FlipperParams {
  FlipperEnd end = FlipperEnd::kFront;
  double pivot_x = 0.25;      ///< Flipper axle (on the main axle) along the chassis (m).
  double pivot_z = 0.0;       ///< Flipper axle height relative to base_link (m).
  double y = 0.29;            ///< Lateral offset of the left flipper's centre plane (m).
  double tip_x = 0.55;        ///< Tip wheel axle at angle 0 (m).
  double tip_z = 0.0;         ///< Tip wheel axle height at angle 0 (m).
  double base_radius = 0.08;  ///< Big wheel on the main axle (m).
  double tip_radius = 0.04;   ///< Tip wheel (m).
  double width = 0.05;        ///< Flipper track width (m).
  double mass = 1.0;          ///< Flipper frame with its wheels (kg), belt elements excluded.
  double lower = -1.0;        ///< Joint limit (rad).
  double upper = 1.5;         ///< Joint limit (rad).

  /// @brief +1 for front flippers, -1 for rear: the tip's direction along the chassis x.
  double direction() const { return end == FlipperEnd::kFront ? 1.0 : -1.0; }
  /// @brief Distance from the axle to the tip wheel axle (m).
  double length() const;
};

/// @brief The flipper tracks and servos (config/robot.yaml `flippers:`), shared by all four.
struct FlipperDrive {
  int element_count = 24;      ///< Chain elements per flipper track.
  double element_mass = 0.06;  ///< One element with its grouser (kg).
  double tension = 200.0;      ///< Flipper chain pretension (N).
  /// Flipper tensioner spring (N/m); negative: the track's `tensioner_stiffness`. A flipper
  /// loop takes up a third of a main loop's slack against its preload travel (tension /
  /// stiffness), so it wants a softer spring to keep its pretension.
  double tensioner_stiffness = -1.0;
  double max_torque = 30.0;    ///< Servo torque limit (N m).
  double max_speed = 0.8;      ///< Servo speed limit (rad/s).
  double servo_gain = 8.0;     ///< Servo speed command per radian of error (1/s).
  double default_front = 0.0;  ///< Front target until commanded otherwise (rad).
  double default_rear = 0.0;   ///< Rear target until commanded otherwise (rad).
};

/// @brief The whole vehicle: chassis box, track side frames, wheels (from the URDF) and tracks.
///
/// The in-class defaults are the flipper-less robot (config/robot_flipperless.yaml); the
/// default robot with four flippers comes from config/robot.yaml and its URDF.
struct VehicleParams {
  double chassis_length = 0.40;  ///< Chassis box along x (m).
  double chassis_width = 0.32;   ///< Chassis box along y (m).
  double chassis_height = 0.12;  ///< Chassis box along z (m).
  double chassis_z = 0.03;       ///< Chassis box centre above base_link (m); base_link is the CoM.
  double chassis_mass = 25.0;    ///< Chassis mass (kg).
  double track_y = 0.23;         ///< Lateral offset of each track's centre plane (m).
  /// Wheels of one track (mirrored to the other side); exactly one sprocket, at least one idler.
  std::vector<WheelParams> wheels{
      {WheelRole::kSprocket, -0.22, -0.06, 0.08, 2.0},
      {WheelRole::kRoadWheel, 0.05, -0.06, 0.08, 1.5},
      {WheelRole::kIdler, 0.28, 0.10, 0.08, 1.5},
  };
  TrackParams track;
  /// Flipper pairs: none, or front and rear (in that order); each mirrored to both sides.
  std::vector<FlipperParams> flippers;
  FlipperDrive flipper;

  /// @brief Number of flippers (0 or 4), indexed end * 2 + side: [fl, fr, rl, rr].
  int flipperCount() const { return 2 * static_cast<int>(flippers.size()); }
  /// @brief Chain pitch radius: wheel radius plus half the plate thickness (m).
  double pitchRadius() const;
  /// @brief Distance from base_link down to the grouser tips of the lowest run (m, positive).
  double groundOffset() const;
  /// @brief Height of the track loop from the grouser tips to its top (m).
  double trackHeight() const;
};

/// @brief Throws Error(kInvalidInput) naming the first bad parameter (zero elements, negative
/// radius, elements longer than the pitch or the wheel circumference, ...).
void validate(const VehicleParams& params);

/// @brief Flipper names in index order: front_left, front_right, rear_left, rear_right.
const char* flipperName(int index);

/// @brief Text name of a wheel role ("sprocket", "idler", "road_wheel").
std::string toString(WheelRole role);

}  // namespace tracked_planner::physics
