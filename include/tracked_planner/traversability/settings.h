#pragma once

#include <string>

#include "tracked_planner/common/robot_limits.h"

namespace YAML {
class Node;
}

namespace tracked_planner::traversability {

/// @brief Parameters of the terrain heuristic; `config/traversability.yaml` mirrors them.
///
/// Lengths are in metres, angles in degrees. The robot limits (the first block) are the robot's:
/// they come from the robot config (RobotLimits, via withRobotLimits()) and are not keys of
/// the YAML; their in-class defaults are RobotLimits' (the flipper-less robot).
struct TraversabilitySettings {
  // --- Robot limits (hard), from RobotLimits ---
  /// @brief Steepest smooth terrain the robot may drive on (normal tilt), degrees.
  double max_slope_deg = RobotLimits{}.max_slope_deg;
  /// @brief Steepest stepped terrain (tilted, with step edges near: stairs), degrees.
  double max_stairs_slope_deg = RobotLimits{}.max_stairs_slope_deg;
  /// @brief Highest step the tracks can climb (or descend) between neighbouring points.
  double max_step = RobotLimits{}.max_step;
  /// @brief Longest hole (m) an edge may bridge: an edge goes to the first column along its
  /// direction with surface on the same level, if that is at most this far.
  double max_gap = RobotLimits{}.max_gap;
  /// @brief Free height the body needs above the contact surface.
  double min_clearance = RobotLimits{}.min_clearance;
  /// @brief Footprint length (along the tracks).
  double footprint_length = RobotLimits{}.footprint_length;
  /// @brief Footprint width (across the tracks); half of it is the hard obstacle inflation.
  double footprint_width = RobotLimits{}.footprint_width;
  /// @brief Chassis underside above the grouser tips; 0: no underbody check (see RobotLimits).
  double underbody_clearance = RobotLimits{}.underbody_clearance;
  /// @brief Horizontal radius of the chassis underside around the centre.
  double underbody_radius = RobotLimits{}.underbody_radius;
  /// @brief Chassis underside length and width: per-heading underbody rectangles (RobotLimits).
  double underbody_length = RobotLimits{}.underbody_length;
  double underbody_width = RobotLimits{}.underbody_width;

  /// @brief Fraction of the columns within half the footprint width that must hold surface
  /// near the local plane (within max_step) for the robot to stand; rejects pole and wall tops.
  double min_support = 0.5;

  /// @brief Occupied voxels in the body band (above max_step, below min_clearance over the
  /// local plane) within half the footprint width that make a point an obstacle; 1 is
  /// strictest, more tolerates isolated returns (vegetation, noise) of real scans.
  int min_obstacle_voxels = 2;

  /// @brief Also check the footprint rectangle (footprint_length x footprint_width) along each
  /// edge's heading: an edge is kept only when heading_obstacle_voxels body-band voxels stand
  /// in neither end's rectangle along it (the disc above misses the footprint's front and back).
  /// The rectangle's band never starts below the point's own height. Real-scan agreement 749
  /// of 800 with it, 733 without; planner propagations the same (docs/findings.md).
  bool heading_footprint = true;

  /// @brief Body-band voxels in a heading's footprint rectangle that block that heading. One:
  /// whatever stands in the rectangle touches the body headed so, and blocking a heading
  /// leaves the point its others, so a stray return does not cut the graph as it would
  /// through min_obstacle_voxels (real-scan agreement 755 -> 771 of 800 with track_support).
  int heading_obstacle_voxels = 1;

  /// @brief Also block the headings along which a track (the outer quarter of the footprint
  /// width on either side, over its length) finds no ground near the local plane ahead of or
  /// behind the centre, or none over a run longer than max_gap (TrackStrips): the robot would
  /// tip into a hole beside it. Sparse ground carries a track, so real scans keep their graph.
  bool track_support = true;

  // --- Surface extraction ---
  /// @brief Treat unknown voxels above the ground as free (builtin worlds store only occupied
  /// voxels); false demands known free space for the whole clearance.
  bool unknown_is_free = true;
  /// @brief Free height above which clearance costs nothing.
  double preferred_clearance = 0.8;

  // --- Normals and classification ---
  /// @brief Radius (3D) of the PCL normal/roughness neighbourhood: about the footprint's
  /// circumscribed radius, since the terrain under the whole footprint sets the robot's
  /// attitude; it also averages stair treads and keeps a climbable step's tilt below max_slope.
  double normal_radius = 0.4;
  /// @brief Fewer neighbours than this gives no reliable plane: the point is an obstacle.
  int min_normal_neighbours = 4;
  /// @brief Normals tilted less than this are "flat".
  double flat_slope_deg = 10.0;
  /// @brief Height jump w.r.t. the local plane that makes a point a "step edge" (raised to
  /// 1.5 voxels on coarse maps so voxel quantisation of ramps is not mistaken for steps).
  double step_edge_height = 0.08;
  /// @brief Plane-fit residual (std. dev.) at which the roughness cost saturates.
  double max_roughness = 0.1;

  // --- Per-point cost = 1 + sum of weighted, normalised terms ---
  double slope_weight = 1.0;      ///< @brief Weight of (slope / max_slope)^2.
  double roughness_weight = 1.0;  ///< @brief Weight of min(roughness / max_roughness, 1).
  double step_weight = 1.0;       ///< @brief Weight of step_height / max_step.
  double clearance_weight = 0.5;  ///< @brief Weight of the clearance deficit in [0, 1].
  double proximity_weight = 0.5;  ///< @brief Weight of obstacle proximity in the soft zone.

  // --- Graph ---
  /// @brief Horizontal neighbour radius in voxels; only primitive grid offsets are used, so
  /// 2.3 gives a 16-connected graph (metric error <= 2.7 % on flat ground).
  /// Directions are primitive offsets within this radius.
  double edge_radius_voxels = 2.3;

  /// @brief Extra relative cost of an edge across a hole (unknown terrain).
  double gap_weight = 0.5;

  // --- Lookup and goal ---
  /// @brief h(p) is "unknown" when no traversable vertex is within this distance of p.
  double lookup_max_distance = 0.5;
  /// @brief A goal is snapped to the nearest traversable vertex within this distance.
  double goal_snap_tolerance = 0.5;
  /// @brief A start is placed on the surface nearest its z when that is within this height (m).
  double start_snap_tolerance = 0.3;
};

/// @brief Throws Error(kInvalidInput) naming the first bad value.
void validate(const TraversabilitySettings& settings);

/// @brief `settings` with the robot limits replaced by `limits` (validated).
TraversabilitySettings withRobotLimits(TraversabilitySettings settings, const RobotLimits& limits);

/// @brief The robot limits `settings` hold.
RobotLimits robotLimits(const TraversabilitySettings& settings);

/// @brief Reads settings from a YAML node (missing keys keep their defaults, unknown keys are
/// rejected, and so is a robot limit: those belong to the robot YAML) and validates them;
/// throws Error(kInvalidInput). The robot limits keep their defaults until withRobotLimits().
TraversabilitySettings traversabilitySettingsFromYaml(const YAML::Node& node);

/// @brief Loads and validates a YAML file (top level or under a `traversability:` key);
/// throws Error(kInvalidInput) for a missing file, bad syntax or bad values.
TraversabilitySettings loadTraversabilitySettings(const std::string& path);

}  // namespace tracked_planner::traversability
