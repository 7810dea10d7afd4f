#include "tracked_planner/ros/node_params.h"

#include <cmath>
#include <limits>

#include "tracked_planner/common/status.h"

namespace tracked_planner::ros_layer {
namespace {

[[noreturn]] void bad(const ros::NodeHandle& pnh, const std::string& name, const std::string& why) {
  throw Error(Status::kInvalidInput, "parameter " + pnh.resolveName(name) + ": " + why);
}

// Optional parameter: absent keeps `value`, present with another type is an error (getParam
// alone would silently keep the default).
template <class T>
bool read(const ros::NodeHandle& pnh, const std::string& name, T& value, const char* type) {
  if (!pnh.hasParam(name)) return false;
  if (!pnh.getParam(name, value)) bad(pnh, name, std::string("must be ") + type);
  return true;
}

bool readDouble(const ros::NodeHandle& pnh, const std::string& name, double& value) {
  if (!pnh.hasParam(name)) return false;
  XmlRpc::XmlRpcValue v;
  pnh.getParam(name, v);
  // Integers are fine where a double is wanted (`time_limit: 30`).
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    value = static_cast<int>(v);
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    value = static_cast<double>(v);
  } else {
    bad(pnh, name, "must be a number");
  }
  if (!std::isfinite(value)) bad(pnh, name, "must be finite");
  return true;
}

double readNonNegative(const ros::NodeHandle& pnh, const std::string& name, double value) {
  readDouble(pnh, name, value);
  if (value < 0.0) bad(pnh, name, "must be >= 0, got " + std::to_string(value));
  return value;
}

std::string readName(const ros::NodeHandle& pnh, const std::string& name, std::string value) {
  read(pnh, name, value, "a string");
  if (value.empty()) bad(pnh, name, "must not be empty");
  return value;
}

std::size_t readCount(const ros::NodeHandle& pnh, const std::string& name, std::size_t value) {
  if (!pnh.hasParam(name)) return value;
  XmlRpc::XmlRpcValue v;
  pnh.getParam(name, v);
  // XML-RPC integers are 32-bit: larger counts (max_map_columns) may be given as doubles.
  double count = 0.0;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    count = static_cast<int>(v);
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    count = static_cast<double>(v);
    if (count != std::floor(count)) bad(pnh, name, "must be an integer");
  } else {
    bad(pnh, name, "must be an integer");
  }
  if (!(count >= 1.0 && count < 1e18)) bad(pnh, name, "must be >= 1, got " + std::to_string(count));
  return static_cast<std::size_t>(count);
}

// A core loader's Error names the key inside the file; prefix the parameter holding the path.
template <class F>
auto loadFile(const ros::NodeHandle& pnh, const std::string& name, F load) {
  const std::string path = readName(pnh, name, "");
  try {
    return load(path);
  } catch (const Error& e) {
    bad(pnh, name, e.what());
  }
}

}  // namespace

PlannerNodeParams loadPlannerNodeParams(const ros::NodeHandle& pnh) {
  PlannerNodeParams p;
  p.map_frame = readName(pnh, "map_frame", p.map_frame);
  p.robot_frame = readName(pnh, "robot_frame", p.robot_frame);
  p.tf_timeout = readNonNegative(pnh, "tf_timeout", p.tf_timeout);
  p.tf_max_age = readNonNegative(pnh, "tf_max_age", p.tf_max_age);
  p.map_limits.max_bytes = readCount(pnh, "max_map_bytes", p.map_limits.max_bytes);
  p.map_limits.max_nodes = readCount(pnh, "max_map_nodes", p.map_limits.max_nodes);
  p.map_limits.max_columns = readCount(pnh, "max_map_columns", p.map_limits.max_columns);
  p.max_marker_motions = readCount(pnh, "max_marker_motions", p.max_marker_motions);
  p.max_marker_vertices = readCount(pnh, "max_marker_vertices", p.max_marker_vertices);
  read(pnh, "use_goal_heading", p.use_goal_heading, "a bool");
  read(pnh, "condition_map", p.condition_map, "a bool");
  p.playback_rate = readNonNegative(pnh, "playback_rate", p.playback_rate);
  p.playback_step = readNonNegative(pnh, "playback_step", p.playback_step);
  if (p.playback_step <= 0.0) bad(pnh, "playback_step", "must be > 0");
  p.robot = loadFile(pnh, "robot_config",
                     [](const std::string& f) { return physics::loadRobotConfig(f); });
  p.traversability = loadFile(pnh, "traversability_config", [](const std::string& f) {
    return traversability::loadTraversabilitySettings(f);
  });
  p.planner = loadFile(pnh, "planner_config",
                       [](const std::string& f) { return planning::loadPlannerSettings(f); });

  planning::PlannerSettings& s = p.planner;
  read(pnh, "planner", s.planner, "a string");
  read(pnh, "controls_per_step", s.controls_per_step, "an integer");
  readDouble(pnh, "time_limit", s.time_limit);
  readDouble(pnh, "goal_radius", s.goal_radius);
  int seed = static_cast<int>(s.seed);
  if (read(pnh, "seed", seed, "an integer")) {
    if (seed < 0) bad(pnh, "seed", "must be >= 0");
    s.seed = static_cast<std::uint32_t>(seed);
  }
  s.max_tree_states = readCount(pnh, "max_tree_states", s.max_tree_states);
  std::string model;
  if (read(pnh, "model", model, "a string")) {
    try {
      s.model = physics::modelTypeFromString(model);
    } catch (const Error& e) {
      bad(pnh, "model", e.what());
    }
  }
  try {
    planning::validate(s);
  } catch (const Error& e) {
    bad(pnh, "planner settings", e.what());
  }
  return p;
}

MapPublisherParams loadMapPublisherParams(const ros::NodeHandle& pnh) {
  MapPublisherParams p;
  p.map = readName(pnh, "map", p.map);
  readDouble(pnh, "resolution", p.resolution);
  if (p.resolution <= 0.0) bad(pnh, "resolution", "must be > 0");
  p.frame_id = readName(pnh, "frame_id", p.frame_id);
  p.rate = readNonNegative(pnh, "rate", p.rate);
  read(pnh, "binary", p.binary, "a bool");
  read(pnh, "publish_robot_tf", p.publish_robot_tf, "a bool");
  p.robot_frame = readName(pnh, "robot_frame", p.robot_frame);
  std::string robot_config;
  if (read(pnh, "robot_config", robot_config, "a string") && !robot_config.empty()) {
    try {
      p.ground_offset = physics::loadRobotConfig(robot_config).vehicle.groundOffset();
    } catch (const Error& e) {
      bad(pnh, "robot_config", e.what());
    }
  }
  int given = 0;
  given += readDouble(pnh, "start_x", p.start_x);
  given += readDouble(pnh, "start_y", p.start_y);
  given += readDouble(pnh, "start_z", p.start_z);
  given += readDouble(pnh, "start_yaw", p.start_yaw);
  p.has_start = given > 0;
  return p;
}

}  // namespace tracked_planner::ros_layer
