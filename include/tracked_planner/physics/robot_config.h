#pragma once

#include <string>

#include "tracked_planner/physics/vehicle_params.h"
#include "tracked_planner/physics/world_settings.h"

namespace tracked_planner::physics {

/// @brief Everything the physics needs about the robot: geometry, tracks and world settings.
struct RobotConfig {
  VehicleParams vehicle;
  WorldSettings world;
};

/// @brief Reads chassis and wheels from a URDF into `vehicle` (track parameters untouched).
///
/// Conventions: link `base_link` with a box collision (the chassis) and an inertial mass; wheel
/// links named `*sprocket*`, `*idler*` or `*road_wheel*` with a cylinder collision, attached to
/// base_link by continuous joints whose origins give the axle positions; the left (y > 0) and
/// right wheels must mirror each other. Throws Error(kInvalidInput) otherwise.
void applyUrdf(const std::string& urdf_path, VehicleParams* vehicle);

/// @brief Loads config/robot.yaml (track parameters, world settings) and the URDF it names
/// (`urdf:`, relative to the YAML file) or `urdf_path` if given; validates everything.
///
/// Unknown keys, wrong types and bad values throw Error(kInvalidInput) naming the key.
RobotConfig loadRobotConfig(const std::string& yaml_path, const std::string& urdf_path = "");

}  // namespace tracked_planner::physics
