#include "tracked_planner/traversability/settings.h"

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "tracked_planner/common/status.h"

namespace tracked_planner::traversability {
namespace {

struct DoubleField {
  const char* key;
  double TraversabilitySettings::*member;
  double min;  // inclusive lower bound
  double max;  // inclusive upper bound
};

// One table drives YAML parsing and validation so the two cannot drift apart.
const std::vector<DoubleField>& doubleFields() {
  using S = TraversabilitySettings;
  static const std::vector<DoubleField> fields{
      {"max_slope_deg", &S::max_slope_deg, 1.0, 89.0},
      {"max_step", &S::max_step, 0.0, 5.0},
      {"min_clearance", &S::min_clearance, 0.01, 10.0},
      {"footprint_length", &S::footprint_length, 0.01, 20.0},
      {"footprint_width", &S::footprint_width, 0.01, 20.0},
      {"min_support", &S::min_support, 0.0, 1.0},
      {"preferred_clearance", &S::preferred_clearance, 0.01, 20.0},
      {"normal_radius", &S::normal_radius, 0.01, 5.0},
      {"flat_slope_deg", &S::flat_slope_deg, 0.0, 89.0},
      {"step_edge_height", &S::step_edge_height, 0.0, 5.0},
      {"max_roughness", &S::max_roughness, 1e-4, 5.0},
      {"slope_weight", &S::slope_weight, 0.0, 1e3},
      {"roughness_weight", &S::roughness_weight, 0.0, 1e3},
      {"step_weight", &S::step_weight, 0.0, 1e3},
      {"clearance_weight", &S::clearance_weight, 0.0, 1e3},
      {"proximity_weight", &S::proximity_weight, 0.0, 1e3},
      {"edge_radius_voxels", &S::edge_radius_voxels, 1.0, 10.0},
      {"max_gap", &S::max_gap, 0.0, 5.0},
      {"gap_weight", &S::gap_weight, 0.0, 1e3},
      {"lookup_max_distance", &S::lookup_max_distance, 1e-3, 100.0},
      {"goal_snap_tolerance", &S::goal_snap_tolerance, 1e-3, 100.0},
  };
  return fields;
}

[[noreturn]] void fail(const std::string& message) {
  throw Error(Status::kInvalidInput, "traversability settings: " + message);
}

}  // namespace

void TraversabilitySettings::validate() const {
  for (const auto& f : doubleFields()) {
    const double v = this->*f.member;
    if (!std::isfinite(v) || v < f.min || v > f.max) {
      std::ostringstream os;
      os << f.key << " = " << v << " is outside [" << f.min << ", " << f.max << "]";
      fail(os.str());
    }
  }
  if (min_obstacle_voxels < 1 || min_obstacle_voxels > 1000) {
    fail("min_obstacle_voxels must be in [1, 1000]");
  }
  if (min_normal_neighbours < 3 || min_normal_neighbours > 1000) {
    fail("min_normal_neighbours must be in [3, 1000]");
  }
  if (flat_slope_deg > max_slope_deg) fail("flat_slope_deg must not exceed max_slope_deg");
  if (preferred_clearance < min_clearance) {
    fail("preferred_clearance must not be below min_clearance");
  }
  // Two floors in one column are at least min_clearance apart; a larger step would let an
  // edge jump between floors.
  if (max_step >= min_clearance) fail("max_step must be below min_clearance");
  if (footprint_width > footprint_length) {
    fail("footprint_width must not exceed footprint_length (width is across the tracks)");
  }
}

TraversabilitySettings traversabilitySettingsFromYaml(const YAML::Node& node) {
  TraversabilitySettings s;
  if (!node || node.IsNull()) return s;
  if (!node.IsMap()) fail("expected a map of key: value");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    bool known = false;
    try {
      for (const auto& f : doubleFields()) {
        if (key == f.key) {
          s.*f.member = kv.second.as<double>();
          known = true;
          break;
        }
      }
      if (!known && key == "unknown_is_free") {
        s.unknown_is_free = kv.second.as<bool>();
        known = true;
      } else if (!known && key == "min_obstacle_voxels") {
        s.min_obstacle_voxels = kv.second.as<int>();
        known = true;
      } else if (!known && key == "min_normal_neighbours") {
        s.min_normal_neighbours = kv.second.as<int>();
        known = true;
      }
    } catch (const YAML::Exception&) {
      fail("bad value for '" + key + "'");
    }
    if (!known) fail("unknown key '" + key + "'");
  }
  s.validate();
  return s;
}

TraversabilitySettings loadTraversabilitySettings(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    fail("cannot read '" + path + "'");
  } catch (const YAML::Exception& e) {
    fail("'" + path + "': " + e.msg);
  }
  if (root.IsMap() && root["traversability"])
    return traversabilitySettingsFromYaml(root["traversability"]);
  return traversabilitySettingsFromYaml(root);
}

}  // namespace tracked_planner::traversability
