#include "cli/plan_json.h"

#include <cmath>

#include "tracked_planner/physics/vehicle_model.h"

namespace tracked_planner::cli {
namespace {

// JSON has no NaN or infinity: unknown or unreachable values become null.
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace

bool independentFlippers(const std::vector<planning::PathPoint>& path) {
  for (const auto& p : path) {
    const auto& f = p.flipper_targets;
    if (f.size() == 4 && (f[0] != f[1] || f[2] != f[3])) return true;
  }
  return false;
}

nlohmann::json pathJson(const std::vector<planning::PathPoint>& path) {
  const bool independent = independentFlippers(path);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : path) {
    const Eigen::Quaterniond q(p.pose.rotation());
    const Eigen::Vector3d t = p.pose.translation();
    nlohmann::json e = {{"t", p.t},
                        {"x", t.x()},
                        {"y", t.y()},
                        {"z", t.z()},
                        {"qx", q.x()},
                        {"qy", q.y()},
                        {"qz", q.z()},
                        {"qw", q.w()},
                        {"left", p.left},
                        {"right", p.right},
                        {"duration", p.duration}};
    const auto& f = p.flipper_targets;
    if (f.size() == 4) {
      // A pair shares one target unless controlled independently; then front and rear are
      // the pairs' means and flipper_targets says what each flipper got.
      e["front"] = 0.5 * (f[0] + f[1]);
      e["rear"] = 0.5 * (f[2] + f[3]);
      if (independent) e["flipper_targets"] = f;
    }
    if (p.flippers.size() == 4) e["flippers"] = p.flippers;
    out.push_back(std::move(e));
  }
  return out;
}

nlohmann::json toJson(const planning::PlanResult& r) {
  const nlohmann::json path = pathJson(r.path);
  const auto& s = r.settings;
  return {{"status", toString(r.status)},
          {"message", r.message},
          {"planning_time_s", r.planning_time_s},
          {"propagations", r.propagations},
          {"expansions", r.expansions},
          {"tree_states", r.tree_states},
          {"goal_distance_m", number(r.goal_distance_m)},
          {"path", path},
          {"path_duration_s", r.path.empty() ? 0.0 : r.path.back().t},
          {"seed", r.seed},
          {"validated", r.validated},
          {"validation_goal_distance_m", number(r.validation_goal_distance_m)},
          {"start",
           r.start ? nlohmann::json({(*r.start)[0], (*r.start)[1], (*r.start)[2], (*r.start)[3]})
                   : nlohmann::json(nullptr)},
          {"goal", {r.goal.x(), r.goal.y(), r.goal.z()}},
          {"goal_yaw", r.goal_yaw ? nlohmann::json(*r.goal_yaw) : nlohmann::json(nullptr)},
          {"h_start", number(r.h_start)},
          {"simulated_time_s", r.simulated_time_s},
          {"settings",
           {{"planner", s.planner},
            {"controls_per_step", s.controls_per_step},
            {"use_heuristic", s.use_heuristic},
            {"model", physics::toString(s.model)},
            {"time_limit", s.time_limit},
            {"goal_radius", s.goal_radius},
            {"goal_yaw_tolerance_deg", s.goal_yaw_tolerance_deg},
            {"workers", s.workers}}}};
}

double noseUpPitch(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d forward = pose.linear().col(0);
  return std::atan2(forward.z(), std::hypot(forward.x(), forward.y()));
}

nlohmann::json plotData(const planning::PlanResult& r) {
  nlohmann::json motions = nlohmann::json::array();
  for (const auto& m : r.motions) {
    motions.push_back({m.from.x(), m.from.y(), m.from.z(), m.to.x(), m.to.y(), m.to.z()});
  }
  nlohmann::json trajectory = nlohmann::json::array();
  nlohmann::json pitch = nlohmann::json::array();
  for (const auto& pose : r.trajectory) {
    const Eigen::Vector3d t = pose.translation();
    trajectory.push_back({t.x(), t.y(), t.z()});
    pitch.push_back(noseUpPitch(pose));
  }
  nlohmann::json path = nlohmann::json::array();
  for (const auto& p : r.path) {
    const Eigen::Vector3d t = p.pose.translation();
    path.push_back({t.x(), t.y(), t.z()});
  }
  return {{"motions", motions},
          {"trajectory", trajectory},
          {"trajectory_pitch", pitch},
          {"trajectory_dt", r.settings.propagation_step},
          {"path", path},
          {"states", pathJson(r.path)},
          {"goal", {r.goal.x(), r.goal.y(), r.goal.z()}},
          {"radius", r.settings.goal_radius},
          {"status", toString(r.status)},
          {"validated", r.validated}};
}

}  // namespace tracked_planner::cli
