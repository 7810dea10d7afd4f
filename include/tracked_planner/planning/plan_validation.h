#pragma once

#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>
#include <Eigen/Geometry>

#include "tracked_planner/physics/health.h"
#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/physics/simulation.h"
#include "tracked_planner/physics/vehicle_model.h"
#include "tracked_planner/planning/physics_validity_checker.h"
#include "tracked_planner/planning/plan_types.h"

namespace tracked_planner::planning {

/// @brief What a re-simulation must keep to count as healthy (see unhealthyReason()): the
/// planner's own validity (PhysicsValidityChecker: finite, not exploding, chain constraint
/// errors within bounds, chassis off the terrain, roll/pitch, on the map).
struct ValidationChecks {
  ValidityLimits limits;  ///< roll/pitch/chassis contact, as the planner applies them
  /// Speed bounds behind "exploding" and the chain's planar/hinge error bounds, as the
  /// planner's propagator applies them (HealthLimits defaults).
  physics::HealthLimits health;
  double map_margin = 0.5;  ///< m the chassis may leave the map's x/y bounds
};

/// @brief The checks the planner applies for `settings` (roll, pitch, chassis contact, margin).
ValidationChecks validationChecksFor(const PlannerSettings& settings);

/// @brief Outcome of re-simulating a plan's controls.
struct ValidationResult {
  bool reached = false;  ///< healthy all the way and the final contact point within the radius
  double goal_distance_m = 0.0;
  std::vector<Eigen::Isometry3d> trajectory;  ///< chassis poses every `sample_period`
  Eigen::Vector3d final_contact = Eigen::Vector3d::Zero();
  /// Why the re-simulation stopped early ("" when every step was healthy), e.g. "the robot
  /// left the map". The trajectory then ends at the first unhealthy step.
  std::string failure;
  double failure_time_s = 0.0;  ///< s after the start of the controls when it stopped
};

/// @brief Re-simulates `path`'s controls from `start` in a fresh world (open loop), as the
/// robot would execute them, and checks the final ground contact point is within `radius` of
/// `goal`. The simulation's health is checked against `checks` where the planner checks it
/// (see unhealthyReason()); the first unhealthy step ends the re-simulation and the plan is not
/// reached.
ValidationResult validatePlan(std::shared_ptr<const octomap::OcTree> map,
                              const physics::RobotConfig& robot, physics::ModelType model,
                              const Eigen::Vector4d& start, const std::vector<PathPoint>& path,
                              const Eigen::Vector3d& goal, double radius, double sample_period,
                              const ValidationChecks& checks = ValidationChecks());

/// @brief Why the simulation's current state is unhealthy under `checks` ("" if healthy);
/// `bounds` is the chassis box (chassisBounds()). Roll, pitch and the map bounds are checked
/// only `at_sample` (a state the planner's validity checker sees: the end of a propagation
/// step); the rest always, as the planner's propagator does after every physics step.
std::string unhealthyReason(const physics::Simulation& sim, const ValidationChecks& checks,
                            const Eigen::AlignedBox3d& bounds, bool at_sample = true);

/// @brief The chassis position box of a map: its x/y extent plus `margin`, 1 m below and 2 m
/// above (the planner's state bounds).
Eigen::AlignedBox3d chassisBounds(const octomap::OcTree& map, double margin);

/// @brief The ground contact point under a chassis pose.
Eigen::Vector3d contactPointOf(const Eigen::Isometry3d& chassis, double ground_offset);

}  // namespace tracked_planner::planning
