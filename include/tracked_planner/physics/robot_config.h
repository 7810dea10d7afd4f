#pragma once

#include <string>

#include "tracked_planner/common/robot_limits.h"
#include "tracked_planner/physics/vehicle_params.h"
#include "tracked_planner/physics/world_settings.h"

namespace tracked_planner::physics {

/// @brief The robot description: geometry, tracks and world settings for the physics, and the
/// limits the terrain graph plans with (one source for both).
struct RobotConfig {
  VehicleParams vehicle;
  WorldSettings world;
  /// @brief The graph's robot limits: footprint and clearance from the geometry
  /// (geometryLimits()) unless the YAML's `limits:` sets them, max step and slopes from
  /// `limits:`.
  RobotLimits limits;
};

/// @brief The outer extent of the robot with its flippers at their default posture: footprint
/// length and width over tracks, flippers and chassis, and the height above the ground contact
/// of the highest part (min_clearance); the other members come from `capabilities`.
RobotLimits geometryLimits(const VehicleParams& vehicle, RobotLimits capabilities = {});

/// @brief Reads chassis and wheels from a URDF into `vehicle` (track parameters untouched).
///
/// Conventions: link `base_link` with a box collision (the chassis) and an inertial mass; wheel
/// links named `*sprocket*`, `*idler*` or `*road_wheel*` with a cylinder collision, attached to
/// base_link by continuous joints whose origins give the axle positions; the left (y > 0) and
/// right wheels must mirror each other. Throws Error(kInvalidInput) otherwise.
void applyUrdf(const std::string& urdf_path, VehicleParams* vehicle);

/// @brief Loads config/robot.yaml (track parameters, world settings, limits) and the URDF it
/// names (`urdf:`, relative to the YAML file) or `urdf_path` if given; validates everything.
///
/// `limits:` holds max_step, max_slope_deg and max_stairs_slope_deg (what the robot can do:
/// not geometry); footprint_length, footprint_width and min_clearance there override the
/// geometry's (geometryLimits()) and are otherwise derived from it.
///
/// Unknown keys, wrong types and bad values throw Error(kInvalidInput) naming the key.
RobotConfig loadRobotConfig(const std::string& yaml_path, const std::string& urdf_path = "");

}  // namespace tracked_planner::physics
