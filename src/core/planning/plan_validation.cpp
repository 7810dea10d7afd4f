#include "tracked_planner/planning/plan_validation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tracked_planner::planning {

Eigen::Vector3d contactPointOf(const Eigen::Isometry3d& chassis, double ground_offset) {
  return chassis * Eigen::Vector3d(0.0, 0.0, -ground_offset);
}

Eigen::AlignedBox3d chassisBounds(const octomap::OcTree& map, double margin) {
  double x0, y0, z0, x1, y1, z1;
  map.getMetricMin(x0, y0, z0);
  map.getMetricMax(x1, y1, z1);
  return Eigen::AlignedBox3d(Eigen::Vector3d(x0 - margin, y0 - margin, z0 - 1.0),
                             Eigen::Vector3d(x1 + margin, y1 + margin, z1 + 2.0));
}

ValidationChecks validationChecksFor(const PlannerSettings& settings) {
  ValidationChecks checks;
  checks.limits.max_roll = settings.max_roll_deg * M_PI / 180.0;
  checks.limits.max_pitch = settings.max_pitch_deg * M_PI / 180.0;
  checks.limits.reject_chassis_contact = settings.reject_chassis_contact;
  checks.map_margin = settings.map_margin;
  return checks;
}

std::string unhealthyReason(const physics::Simulation& sim, const ValidationChecks& checks,
                            const Eigen::AlignedBox3d& bounds, bool at_sample) {
  // The same checks and order as the planner: PhysicsPropagator::flagsOf after every physics
  // step, PhysicsValidityChecker (roll, pitch, map) on the state ending each propagation step.
  // The stream is built only for a failure (this runs every physics step).
  const physics::Health h = sim.health(checks.health);
  const physics::HealthLimits& bound = checks.health;
  if (h.non_finite) return "the simulation produced a non-finite state";
  if (h.exploding) {
    std::ostringstream why;
    why << "the simulation exploded (body speed " << h.max_linear_speed << " m/s, spin "
        << h.max_angular_speed << " rad/s over the physical bound)";
    return why.str();
  }
  if (h.planarBroken(bound)) {
    std::ostringstream why;
    why << "a track link is " << h.max_planar_error << " m off its track plane (bound "
        << bound.max_planar_error << " m)";
    return why.str();
  }
  if (h.hingeBroken(bound)) {
    std::ostringstream why;
    why << "a chain hinge opened by " << h.max_hinge_error << " m (bound " << bound.max_hinge_error
        << " m)";
    return why.str();
  }
  if (checks.limits.reject_chassis_contact && h.chassis_contact) {
    return "the chassis touches the terrain";
  }
  if (!at_sample) return "";
  if (std::abs(h.roll) > checks.limits.max_roll) return "the robot rolls over the limit";
  if (std::abs(h.pitch) > checks.limits.max_pitch) return "the robot pitches over the limit";
  if (!bounds.contains(sim.chassisPose().translation())) return "the robot left the map";
  return "";
}

ValidationResult validatePlan(std::shared_ptr<const octomap::OcTree> map,
                              const physics::RobotConfig& robot, physics::ModelType model,
                              const Eigen::Vector4d& start, const std::vector<PathPoint>& path,
                              const Eigen::Vector3d& goal, double radius, double sample_period,
                              const ValidationChecks& checks) {
  const Eigen::AlignedBox3d bounds = chassisBounds(*map, checks.map_margin);
  physics::Simulation sim(std::move(map), robot.vehicle, model, robot.world);
  sim.placeRobot(start[0], start[1], start[2], start[3]);
  const double t0 = sim.time();
  ValidationResult result;
  result.trajectory.push_back(sim.chassisPose());
  const long per_sample = std::max(1L, std::lround(sample_period / sim.stepTime()));
  for (const PathPoint& p : path) {
    if (p.duration <= 0.0 || !result.failure.empty()) continue;
    sim.setTrackSpeeds(p.left, p.right);
    for (std::size_t f = 0; f < p.flipper_targets.size(); ++f)
      sim.setFlipperTarget(static_cast<int>(f), p.flipper_targets[f]);
    const long steps = std::lround(p.duration / sim.stepTime());
    for (long i = 1; i <= steps; ++i) {
      sim.step();
      // Checked when the planner checks: its propagator after every step (a blown-up or
      // fallen robot is never simulated further; a NaN state would only get worse, and ODE
      // aborts on some), its validity checker on the state ending each propagation step.
      const bool at_sample = i % per_sample == 0 || i == steps;
      result.failure = unhealthyReason(sim, checks, bounds, at_sample);
      if (!result.failure.empty()) {
        result.failure_time_s = sim.time() - t0;
        result.trajectory.push_back(sim.chassisPose());
        break;
      }
      if (at_sample) result.trajectory.push_back(sim.chassisPose());
    }
  }
  result.final_contact = contactPointOf(sim.chassisPose(), robot.vehicle.groundOffset());
  result.goal_distance_m = (result.final_contact - goal).norm();
  result.reached = result.failure.empty() && std::isfinite(result.goal_distance_m) &&
                   result.goal_distance_m <= radius;
  return result;
}

}  // namespace tracked_planner::planning
