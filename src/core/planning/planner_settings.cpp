#include "tracked_planner/planning/planner_settings.h"

#include <cmath>
#include <set>

#include <yaml-cpp/yaml.h>

#include "tracked_planner/common/status.h"

namespace tracked_planner::planning {
namespace {

[[noreturn]] void bad(const std::string& what) {
  throw Error(Status::kInvalidInput, "planner setting " + what);
}

void requirePositive(double value, const std::string& name) {
  if (!std::isfinite(value) || value <= 0.0) bad(name + " must be finite and > 0");
}

}  // namespace

void validate(const PlannerSettings& s) {
  static const std::set<std::string> kPlanners{"kpiece", "rrt", "sst", "est", "pdst"};
  if (!kPlanners.count(s.planner)) {
    bad("planner: unknown planner '" + s.planner + "' (kpiece, rrt, sst, est, pdst)");
  }
  if (s.controls_per_step < 1 || s.controls_per_step > 1024) {
    bad("controls_per_step must be in [1, 1024], got " + std::to_string(s.controls_per_step));
  }
  requirePositive(s.time_limit, "time_limit");
  if (s.time_limit > 24 * 3600.0) bad("time_limit must be at most one day");
  requirePositive(s.goal_radius, "goal_radius");
  if (!(s.goal_yaw_tolerance_deg > 0.0 && s.goal_yaw_tolerance_deg <= 180.0)) {
    bad("goal_yaw_tolerance_deg must be in (0, 180]");
  }
  requirePositive(s.propagation_step, "propagation_step");
  if (s.min_control_steps < 1 || s.max_control_steps < s.min_control_steps) {
    bad("control steps need 1 <= min_control_steps <= max_control_steps");
  }
  if (s.failure_backoff_steps < 0) bad("failure_backoff_steps must be >= 0");
  if (s.workers < 1 || s.workers > 64) bad("workers must be in [1, 64]");
  requirePositive(s.max_roll_deg, "max_roll_deg");
  requirePositive(s.max_pitch_deg, "max_pitch_deg");
  if (!std::isfinite(s.map_margin) || s.map_margin < 0.0) bad("map_margin must be >= 0");
  if (s.max_tree_states < 2) bad("max_tree_states must be at least 2");
}

PlannerSettings loadPlannerSettings(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw Error(Status::kInvalidInput, path + ": " + e.what());
  }
  PlannerSettings s;
  const YAML::Node node = root["planner"];
  if (!node) return s;
  if (!node.IsMap()) throw Error(Status::kInvalidInput, path + ": 'planner' must be a map");
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    const YAML::Node& v = item.second;
    try {
      if (key == "planner")
        s.planner = v.as<std::string>();
      else if (key == "controls_per_step")
        s.controls_per_step = v.as<int>();
      else if (key == "use_heuristic")
        s.use_heuristic = v.as<bool>();
      else if (key == "model")
        s.model = physics::modelTypeFromString(v.as<std::string>());
      else if (key == "time_limit")
        s.time_limit = v.as<double>();
      else if (key == "seed")
        s.seed = v.as<std::uint32_t>();
      else if (key == "goal_radius")
        s.goal_radius = v.as<double>();
      else if (key == "goal_yaw_tolerance_deg")
        s.goal_yaw_tolerance_deg = v.as<double>();
      else if (key == "propagation_step")
        s.propagation_step = v.as<double>();
      else if (key == "min_control_steps")
        s.min_control_steps = v.as<int>();
      else if (key == "max_control_steps")
        s.max_control_steps = v.as<int>();
      else if (key == "failure_backoff_steps")
        s.failure_backoff_steps = v.as<int>();
      else if (key == "workers")
        s.workers = v.as<int>();
      else if (key == "max_roll_deg")
        s.max_roll_deg = v.as<double>();
      else if (key == "max_pitch_deg")
        s.max_pitch_deg = v.as<double>();
      else if (key == "reject_chassis_contact")
        s.reject_chassis_contact = v.as<bool>();
      else if (key == "map_margin")
        s.map_margin = v.as<double>();
      else if (key == "max_tree_states")
        s.max_tree_states = v.as<std::size_t>();
      else if (key == "stop_at_first_solution")
        s.stop_at_first_solution = v.as<bool>();
      else if (key == "planner_params") {
        for (const auto& p : v)
          s.planner_params[p.first.as<std::string>()] = p.second.as<std::string>();
      } else {
        throw Error(Status::kInvalidInput, path + ": unknown key planner." + key);
      }
    } catch (const YAML::Exception& e) {
      throw Error(Status::kInvalidInput, path + ": planner." + key + ": " + e.what());
    }
  }
  validate(s);
  return s;
}

}  // namespace tracked_planner::planning
