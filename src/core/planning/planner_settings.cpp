#include "tracked_planner/planning/planner_settings.h"

#include <cmath>
#include <set>

#include <yaml-cpp/yaml.h>

#include "tracked_planner/common/status.h"
#include "tracked_planner/common/yaml_fields.h"

namespace tracked_planner::planning {
namespace {

[[noreturn]] void bad(const std::string& what) {
  throw Error(Status::kInvalidInput, "planner setting " + what);
}

void requirePositive(double value, const std::string& name) {
  if (!std::isfinite(value) || value <= 0.0) bad(name + " must be finite and > 0");
}

}  // namespace

FlipperControl flipperControlFromString(const std::string& name) {
  if (name == "pairs") return FlipperControl::kPairs;
  if (name == "independent") return FlipperControl::kIndependent;
  if (name == "fixed") return FlipperControl::kFixed;
  throw Error(Status::kInvalidInput,
              "unknown flipper control '" + name + "' (pairs, independent, fixed)");
}

std::string toString(FlipperControl control) {
  switch (control) {
    case FlipperControl::kPairs:
      return "pairs";
    case FlipperControl::kIndependent:
      return "independent";
    case FlipperControl::kFixed:
      break;
  }
  return "fixed";
}

void validate(const PlannerSettings& s) {
  static const std::set<std::string> kPlanners{"kpiece", "rrt", "sst", "est", "pdst"};
  if (!kPlanners.count(s.planner)) {
    bad("planner: unknown planner '" + s.planner + "' (kpiece, rrt, sst, est, pdst)");
  }
  if (s.controls_per_step < 1 || s.controls_per_step > 1024) {
    bad("controls_per_step must be in [1, 1024], got " + std::to_string(s.controls_per_step));
  }
  if (!(s.lazy_slack >= 0.0 && s.lazy_slack <= 1.0)) bad("lazy_slack must be in [0, 1]");
  if (s.candidate_batch < 1 || s.candidate_batch > 1024)
    bad("candidate_batch must be in [1, 1024]");
  const CandidateSampling& c = s.candidates;
  const auto probability = [](double p) { return p >= 0.0 && p <= 1.0; };
  if (!probability(c.track_keep_probability)) bad("track_keep_probability must be in [0, 1]");
  if (!std::isfinite(c.track_noise) || c.track_noise < 0.0) bad("track_noise must be >= 0");
  if (!c.uniform_flippers && c.postures.empty()) bad("flipper_postures must not be empty");
  for (const auto& posture : c.postures) {
    if (!std::isfinite(posture[0]) || !std::isfinite(posture[1])) {
      bad("flipper_postures must be finite");
    }
  }
  if (!std::isfinite(c.posture_noise) || c.posture_noise < 0.0) {
    bad("flipper_posture_noise must be >= 0");
  }
  if (!probability(c.flipper_keep_probability)) bad("flipper_keep_probability must be in [0, 1]");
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
  using S = PlannerSettings;
  static const YamlFields<S> fields = [] {
    YamlFields<S> f;
    f.add("planner", &S::planner);
    f.add("controls_per_step", &S::controls_per_step);
    f.add("candidate_evaluation", [](const YAML::Node& v, S& s) {
      const std::string mode = v.as<std::string>();
      if (mode != "lazy" && mode != "all") {
        bad("candidate_evaluation: unknown mode '" + mode + "' (lazy, all)");
      }
      s.lazy_candidates = mode == "lazy";
    });
    f.add("lazy_slack", &S::lazy_slack);
    f.add("candidate_batch", &S::candidate_batch);
    f.add("use_heuristic", &S::use_heuristic);
    f.add("progress_by_heuristic", &S::progress_by_heuristic);
    f.add("model", [](const YAML::Node& v, S& s) {
      s.model = physics::modelTypeFromString(v.as<std::string>());
    });
    f.add("flipper_control", [](const YAML::Node& v, S& s) {
      s.flipper_control = flipperControlFromString(v.as<std::string>());
    });
    f.add("track_keep_probability",
          [](const YAML::Node& v, S& s) { s.candidates.track_keep_probability = v.as<double>(); });
    f.add("track_noise",
          [](const YAML::Node& v, S& s) { s.candidates.track_noise = v.as<double>(); });
    f.add("flipper_sampling", [](const YAML::Node& v, S& s) {
      const std::string mode = v.as<std::string>();
      if (mode != "postures" && mode != "uniform") {
        bad("flipper_sampling: unknown mode '" + mode + "' (postures, uniform)");
      }
      s.candidates.uniform_flippers = mode == "uniform";
    });
    f.add("flipper_postures", [](const YAML::Node& v, S& s) {
      s.candidates.postures = v.as<std::vector<std::array<double, 2>>>();
    });
    f.add("flipper_posture_noise",
          [](const YAML::Node& v, S& s) { s.candidates.posture_noise = v.as<double>(); });
    f.add("flipper_keep_probability", [](const YAML::Node& v, S& s) {
      s.candidates.flipper_keep_probability = v.as<double>();
    });
    f.add("time_limit", &S::time_limit);
    f.add("seed", &S::seed);
    f.add("goal_radius", &S::goal_radius);
    f.add("goal_yaw_tolerance_deg", &S::goal_yaw_tolerance_deg);
    f.add("propagation_step", &S::propagation_step);
    f.add("min_control_steps", &S::min_control_steps);
    f.add("max_control_steps", &S::max_control_steps);
    f.add("failure_backoff_steps", &S::failure_backoff_steps);
    f.add("workers", &S::workers);
    f.add("max_roll_deg", &S::max_roll_deg);
    f.add("max_pitch_deg", &S::max_pitch_deg);
    f.add("reject_chassis_contact", &S::reject_chassis_contact);
    f.add("map_margin", &S::map_margin);
    f.add("max_tree_states", &S::max_tree_states);
    f.add("stop_at_first_solution", &S::stop_at_first_solution);
    // Names and values are checked against the planner's own ParamSet when it is built.
    f.add("planner_params", [](const YAML::Node& v, S& s) {
      for (const auto& p : v)
        s.planner_params[p.first.as<std::string>()] = p.second.as<std::string>();
    });
    return f;
  }();
  PlannerSettings s;
  fields.read(yamlSection(loadYamlFile(path), "planner", path), "planner", path, &s);
  validate(s);
  return s;
}

}  // namespace tracked_planner::planning
