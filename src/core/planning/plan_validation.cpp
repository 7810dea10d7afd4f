#include "tracked_planner/planning/plan_validation.h"

#include <cmath>

#include "tracked_planner/physics/simulation.h"

namespace tracked_planner::planning {

Eigen::Vector3d contactPointOf(const Eigen::Isometry3d& chassis, double ground_offset) {
  return chassis * Eigen::Vector3d(0.0, 0.0, -ground_offset);
}

ValidationResult validatePlan(std::shared_ptr<const octomap::OcTree> map,
                              const physics::RobotConfig& robot, physics::ModelType model,
                              const Eigen::Vector4d& start, const std::vector<PathPoint>& path,
                              const Eigen::Vector3d& goal, double radius, double sample_period) {
  physics::Simulation sim(std::move(map), robot.vehicle, model, robot.world);
  sim.placeRobot(start[0], start[1], start[2], start[3]);
  ValidationResult result;
  result.trajectory.push_back(sim.chassisPose());
  const long per_sample = std::max(1L, std::lround(sample_period / sim.stepTime()));
  for (const PathPoint& p : path) {
    if (p.duration <= 0.0) continue;
    sim.setTrackSpeeds(p.left, p.right);
    const long steps = std::lround(p.duration / sim.stepTime());
    for (long i = 1; i <= steps; ++i) {
      sim.step();
      if (i % per_sample == 0 || i == steps) result.trajectory.push_back(sim.chassisPose());
    }
  }
  result.final_contact = contactPointOf(sim.chassisPose(), robot.vehicle.groundOffset());
  result.goal_distance_m = (result.final_contact - goal).norm();
  result.reached = std::isfinite(result.goal_distance_m) && result.goal_distance_m <= radius;
  return result;
}

}  // namespace tracked_planner::planning
