#include "tracked_planner/traversability/settings.h"

#include <yaml-cpp/yaml.h>

#include "tracked_planner/common/status.h"
#include "tracked_planner/common/yaml_fields.h"

namespace tracked_planner::traversability {
namespace {

const char* const kOrigin = "traversability settings";
const char* const kSection = "traversability";

// One table drives YAML parsing and the range checks so the two cannot drift apart.
const YamlFields<TraversabilitySettings>& fields() {
  using S = TraversabilitySettings;
  static const YamlFields<S> table = [] {
    YamlFields<S> f;
    f.add("min_support", &S::min_support, 0.0, 1.0);
    f.add("preferred_clearance", &S::preferred_clearance, 0.01, 20.0);
    f.add("normal_radius", &S::normal_radius, 0.01, 5.0);
    f.add("flat_slope_deg", &S::flat_slope_deg, 0.0, 89.0);
    f.add("step_edge_height", &S::step_edge_height, 0.0, 5.0);
    f.add("max_roughness", &S::max_roughness, 1e-4, 5.0);
    f.add("slope_weight", &S::slope_weight, 0.0, 1e3);
    f.add("roughness_weight", &S::roughness_weight, 0.0, 1e3);
    f.add("step_weight", &S::step_weight, 0.0, 1e3);
    f.add("clearance_weight", &S::clearance_weight, 0.0, 1e3);
    f.add("proximity_weight", &S::proximity_weight, 0.0, 1e3);
    f.add("edge_radius_voxels", &S::edge_radius_voxels, 1.0, 10.0);
    f.add("gap_weight", &S::gap_weight, 0.0, 1e3);
    f.add("lookup_max_distance", &S::lookup_max_distance, 1e-3, 100.0);
    f.add("goal_snap_tolerance", &S::goal_snap_tolerance, 1e-3, 100.0);
    f.add("start_snap_tolerance", &S::start_snap_tolerance, 1e-3, 100.0);
    f.add("unknown_is_free", &S::unknown_is_free);
    f.add("min_obstacle_voxels", &S::min_obstacle_voxels);
    f.add("heading_footprint", &S::heading_footprint);
    f.add("heading_obstacle_voxels", &S::heading_obstacle_voxels);
    f.add("track_support", &S::track_support);
    f.add("min_normal_neighbours", &S::min_normal_neighbours);
    return f;
  }();
  return table;
}

[[noreturn]] void fail(const std::string& message) {
  throw Error(Status::kInvalidInput, std::string(kOrigin) + ": " + message);
}

// The robot limits are the robot's (one description: URDF + robot YAML); a heuristic file that
// still sets one is refused with where it belongs rather than silently overridden.
void rejectRobotLimits(const YAML::Node& node, const std::string& section,
                       const std::string& origin) {
  if (!node.IsMap()) return;  // the table reports it
  for (const char* key :
       {"max_slope_deg", "max_stairs_slope_deg", "max_step", "max_gap", "min_clearance",
        "footprint_length", "footprint_width", "underbody_clearance", "underbody_radius",
        "underbody_length", "underbody_width"}) {
    if (node[key]) {
      throw Error(Status::kInvalidInput, origin + ": " + qualifiedKey(section, key) +
                                             " is a robot limit: set limits." + key +
                                             " in the robot YAML (config/robot.yaml) instead");
    }
  }
}

TraversabilitySettings fromYaml(const YAML::Node& node, const std::string& section,
                                const std::string& origin) {
  TraversabilitySettings s;
  rejectRobotLimits(node, section, origin);
  fields().read(node, section, origin, &s);
  validate(s);
  return s;
}

}  // namespace

void validate(const TraversabilitySettings& s) {
  validate(robotLimits(s), kOrigin);
  fields().checkRanges(s, std::string(kOrigin) + ": ");
  if (s.min_obstacle_voxels < 1 || s.min_obstacle_voxels > 1000) {
    fail("min_obstacle_voxels must be in [1, 1000]");
  }
  if (s.heading_obstacle_voxels < 1 || s.heading_obstacle_voxels > 1000) {
    fail("heading_obstacle_voxels must be in [1, 1000]");
  }
  if (s.min_normal_neighbours < 3 || s.min_normal_neighbours > 1000) {
    fail("min_normal_neighbours must be in [3, 1000]");
  }
  if (s.flat_slope_deg > s.max_slope_deg) fail("flat_slope_deg must not exceed max_slope_deg");
  if (s.preferred_clearance < s.min_clearance) {
    fail("preferred_clearance must not be below min_clearance");
  }
}

TraversabilitySettings withRobotLimits(TraversabilitySettings s, const RobotLimits& limits) {
  validate(limits);
  s.max_slope_deg = limits.max_slope_deg;
  s.max_stairs_slope_deg = limits.max_stairs_slope_deg;
  s.max_step = limits.max_step;
  s.max_gap = limits.max_gap;
  s.min_clearance = limits.min_clearance;
  s.footprint_length = limits.footprint_length;
  s.footprint_width = limits.footprint_width;
  s.underbody_clearance = limits.underbody_clearance;
  s.underbody_radius = limits.underbody_radius;
  s.underbody_length = limits.underbody_length;
  s.underbody_width = limits.underbody_width;
  validate(s);
  return s;
}

RobotLimits robotLimits(const TraversabilitySettings& s) {
  RobotLimits l;
  l.max_slope_deg = s.max_slope_deg;
  l.max_stairs_slope_deg = s.max_stairs_slope_deg;
  l.max_step = s.max_step;
  l.max_gap = s.max_gap;
  l.min_clearance = s.min_clearance;
  l.footprint_length = s.footprint_length;
  l.footprint_width = s.footprint_width;
  l.underbody_clearance = s.underbody_clearance;
  l.underbody_radius = s.underbody_radius;
  l.underbody_length = s.underbody_length;
  l.underbody_width = s.underbody_width;
  return l;
}

TraversabilitySettings traversabilitySettingsFromYaml(const YAML::Node& node) {
  return fromYaml(node, kSection, kOrigin);
}

TraversabilitySettings loadTraversabilitySettings(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  if (root.IsMap() && root[kSection]) return fromYaml(root[kSection], kSection, path);
  return fromYaml(root, "", path);
}

}  // namespace tracked_planner::traversability
