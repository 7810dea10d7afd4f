#include "tracked_planner/physics/robot_config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include "tracked_planner/common/status.h"
#include "tracked_planner/common/yaml_fields.h"

namespace tracked_planner::physics {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw Error(Status::kInvalidInput, what);
}

const YamlFields<ContactMaterial>& materialFields() {
  using M = ContactMaterial;
  static const YamlFields<M> table = [] {
    YamlFields<M> f;
    f.add("mu", &M::mu);
    f.add("mu2", &M::mu2);
    f.add("soft_erp", &M::soft_erp);
    f.add("soft_cfm", &M::soft_cfm);
    f.add("slip1", &M::slip1);
    return f;
  }();
  return table;
}

// The world.materials section: one ContactMaterial per pair of surfaces.
const YamlFields<WorldSettings>& materialsFields() {
  using W = WorldSettings;
  static const YamlFields<W> table = [] {
    YamlFields<W> f;
    f.addSection("track_terrain", materialFields(), [](W& w) { return &w.track_terrain; });
    f.addSection("wheel_track", materialFields(), [](W& w) { return &w.wheel_track; });
    f.addSection("sprocket_link", materialFields(), [](W& w) { return &w.sprocket_link; });
    f.addSection("chassis_terrain", materialFields(), [](W& w) { return &w.chassis_terrain; });
    f.addSection("default", materialFields(), [](W& w) { return &w.default_material; });
    return f;
  }();
  return table;
}

const YamlFields<WorldSettings>& worldFields() {
  using W = WorldSettings;
  static const YamlFields<W> table = [] {
    YamlFields<W> f;
    f.add("step", &W::step);
    f.add("iterations", &W::iterations);
    f.add("surface_iterations", &W::surface_iterations);
    f.add("chain_substeps", &W::chain_substeps);
    f.add("chain_erp", &W::chain_erp);
    f.add("chain_warm_start", &W::chain_warm_start);
    f.add("chain_solver", &W::chain_solver);
    f.add("chain_projection", &W::chain_projection);
    f.add("chain_projection_every_substep", &W::chain_projection_every_substep);
    f.add("chain_projection_threshold", &W::chain_projection_threshold);
    f.add("chain_link_max_rate", &W::chain_link_max_rate);
    f.add("terrain_exposed_faces", &W::terrain_exposed_faces);
    f.add("terrain_fine_normals", &W::terrain_fine_normals);
    f.add("erp", &W::erp);
    f.add("cfm", &W::cfm);
    f.add("gravity", &W::gravity);
    f.add("surface_layer", &W::surface_layer);
    f.add("max_correcting_vel", &W::max_correcting_vel);
    f.add("max_contacts_per_geom", &W::max_contacts_per_geom);
    f.add("settle_time", &W::settle_time);
    f.add("deterministic", &W::deterministic);
    f.add("belt_slip", &W::belt_slip);
    f.addSection("materials", materialsFields(), [](W& w) { return &w; });
    return f;
  }();
  return table;
}

const YamlFields<TrackParams>& trackFields() {
  using T = TrackParams;
  static const YamlFields<T> table = [] {
    YamlFields<T> f;
    f.add("element_count", &T::element_count);
    f.add("element_length", &T::element_length);
    f.add("element_thickness", &T::element_thickness);
    f.add("grouser_height", &T::grouser_height);
    f.add("grouser_thickness", &T::grouser_thickness);
    f.add("width", &T::width);
    f.add("element_mass", &T::element_mass);
    f.add("track_body_mass", &T::track_body_mass);
    f.add("max_speed", &T::max_speed);
    f.add("max_torque", &T::max_torque);
    f.add("max_acceleration", &T::max_acceleration);
    f.add("max_backbend", &T::max_backbend);
    f.add("tension", &T::tension);
    f.add("tensioner_stiffness", &T::tensioner_stiffness);
    f.add("tensioner_damping", &T::tensioner_damping);
    f.add("tensioner_travel", &T::tensioner_travel);
    f.add("tensioner_inner_stop", &T::tensioner_inner_stop);
    f.add("wheel_clearance", &T::wheel_clearance);
    return f;
  }();
  return table;
}

const YamlFields<FlipperDrive>& flipperFields() {
  using F = FlipperDrive;
  static const YamlFields<F> table = [] {
    YamlFields<F> f;
    f.add("element_count", &F::element_count);
    f.add("element_mass", &F::element_mass);
    f.add("tension", &F::tension);
    f.add("tensioner_stiffness", &F::tensioner_stiffness);
    f.add("max_torque", &F::max_torque);
    f.add("max_speed", &F::max_speed);
    f.add("servo_gain", &F::servo_gain);
    f.add("default_front", &F::default_front);
    f.add("default_rear", &F::default_rear);
    return f;
  }();
  return table;
}

// `limits:` as written: the geometric ones only when given (they override the URDF's).
struct LimitsYaml {
  RobotLimits capabilities;
  std::optional<double> footprint_length, footprint_width, min_clearance, underbody_clearance,
      underbody_radius, underbody_length, underbody_width;
};

const YamlFields<LimitsYaml>& limitsFields() {
  using L = LimitsYaml;
  static const YamlFields<L> table = [] {
    YamlFields<L> f;
    f.add("max_step", [](const YAML::Node& v, L& l) { l.capabilities.max_step = v.as<double>(); });
    f.add("max_gap", [](const YAML::Node& v, L& l) { l.capabilities.max_gap = v.as<double>(); });
    f.add("max_slope_deg",
          [](const YAML::Node& v, L& l) { l.capabilities.max_slope_deg = v.as<double>(); });
    f.add("max_stairs_slope_deg",
          [](const YAML::Node& v, L& l) { l.capabilities.max_stairs_slope_deg = v.as<double>(); });
    f.add("footprint_length",
          [](const YAML::Node& v, L& l) { l.footprint_length = v.as<double>(); });
    f.add("footprint_width", [](const YAML::Node& v, L& l) { l.footprint_width = v.as<double>(); });
    f.add("min_clearance", [](const YAML::Node& v, L& l) { l.min_clearance = v.as<double>(); });
    f.add("underbody_clearance",
          [](const YAML::Node& v, L& l) { l.underbody_clearance = v.as<double>(); });
    f.add("underbody_radius",
          [](const YAML::Node& v, L& l) { l.underbody_radius = v.as<double>(); });
    f.add("underbody_length",
          [](const YAML::Node& v, L& l) { l.underbody_length = v.as<double>(); });
    f.add("underbody_width", [](const YAML::Node& v, L& l) { l.underbody_width = v.as<double>(); });
    return f;
  }();
  return table;
}

// The file's top level: the URDF it names and the sections.
struct RobotYaml {
  std::string urdf;
  RobotConfig config;
  LimitsYaml limits;
};

const YamlFields<RobotYaml>& robotFields() {
  using R = RobotYaml;
  static const YamlFields<R> table = [] {
    YamlFields<R> f;
    f.add("urdf", &R::urdf);
    f.addSection("track", trackFields(), [](R& r) { return &r.config.vehicle.track; });
    f.addSection("flippers", flipperFields(), [](R& r) { return &r.config.vehicle.flipper; });
    f.addSection("world", worldFields(), [](R& r) { return &r.config.world; });
    f.addSection("limits", limitsFields(), [](R& r) { return &r.limits; });
    return f;
  }();
  return table;
}

WheelRole roleOf(const std::string& name, bool* ok) {
  *ok = true;
  if (name.find("sprocket") != std::string::npos) return WheelRole::kSprocket;
  if (name.find("idler") != std::string::npos) return WheelRole::kIdler;
  if (name.find("road_wheel") != std::string::npos) return WheelRole::kRoadWheel;
  *ok = false;
  return WheelRole::kRoadWheel;
}

struct FoundFlipper {
  FlipperParams params;
  std::string name;
};

// A flipper joint: revolute from base_link, axis -y at the front and +y at the rear (a positive
// angle raises the tip), child link with two cylinder collisions (big wheel at the joint, tip
// wheel beyond it) in the joint frame at angle 0.
FoundFlipper readFlipper(const urdf::ModelInterface& model, const urdf::Joint& joint) {
  const std::string& name = joint.name;
  if (joint.type != urdf::Joint::REVOLUTE || !joint.limits)
    fail("URDF flipper joint " + name + " must be revolute with limits");
  const urdf::Pose& o = joint.parent_to_joint_origin_transform;
  double roll, pitch, yaw;
  o.rotation.getRPY(roll, pitch, yaw);
  if (std::abs(roll) + std::abs(pitch) + std::abs(yaw) > 1e-9)
    fail("URDF flipper joint " + name + " must not rotate its frame (rpy 0 0 0)");
  FoundFlipper found;
  found.name = name;
  FlipperParams& f = found.params;
  f.end = o.position.x > 0.0 ? FlipperEnd::kFront : FlipperEnd::kRear;
  if (std::abs(joint.axis.x) > 1e-9 || std::abs(joint.axis.z) > 1e-9 ||
      std::abs(joint.axis.y + f.direction()) > 1e-9) {
    fail("URDF flipper joint " + name + " needs axis " +
         (f.end == FlipperEnd::kFront ? "0 -1 0 (front)" : "0 1 0 (rear)") +
         " so that a positive angle raises the tip");
  }
  f.pivot_x = o.position.x;
  f.pivot_z = o.position.z;
  f.y = o.position.y;
  f.lower = joint.limits->lower;
  f.upper = joint.limits->upper;
  urdf::LinkConstSharedPtr link = model.getLink(joint.child_link_name);
  std::vector<std::pair<urdf::Vector3, double>> wheels;  // (origin, radius)
  for (const urdf::CollisionSharedPtr& c : link->collision_array) {
    if (!c->geometry || c->geometry->type != urdf::Geometry::CYLINDER) continue;
    const auto* cyl = dynamic_cast<const urdf::Cylinder*>(c->geometry.get());
    wheels.emplace_back(c->origin.position, cyl->radius);
    f.width = cyl->length;
  }
  if (wheels.size() != 2)
    fail("URDF flipper " + link->name + " needs two cylinder collisions (big wheel, tip wheel)");
  auto dist = [](const urdf::Vector3& v) { return std::hypot(v.x, v.z); };
  if (dist(wheels[0].first) > dist(wheels[1].first)) std::swap(wheels[0], wheels[1]);
  if (dist(wheels[0].first) > 1e-6 || std::abs(wheels[0].first.y) > 1e-6 ||
      std::abs(wheels[1].first.y) > 1e-6) {
    fail("URDF flipper " + link->name + ": its big wheel must sit on the joint axis");
  }
  f.base_radius = wheels[0].second;
  f.tip_radius = wheels[1].second;
  f.tip_x = f.pivot_x + wheels[1].first.x;
  f.tip_z = f.pivot_z + wheels[1].first.z;
  f.mass = link->inertial ? link->inertial->mass : 1.0;
  return found;
}

bool sameFlipper(const FlipperParams& l, const FlipperParams& r) {
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-6; };
  return same(l.pivot_x, r.pivot_x) && same(l.pivot_z, r.pivot_z) && same(l.y, -r.y) &&
         same(l.tip_x, r.tip_x) && same(l.tip_z, r.tip_z) && same(l.base_radius, r.base_radius) &&
         same(l.tip_radius, r.tip_radius) && same(l.width, r.width) && same(l.mass, r.mass) &&
         same(l.lower, r.lower) && same(l.upper, r.upper);
}

void applyUrdfFlippers(const urdf::ModelInterface& model, const std::string& urdf_path,
                       VehicleParams* vehicle) {
  // [end][side]
  std::vector<FoundFlipper> found[2][2];
  for (const auto& kv : model.joints_) {
    const urdf::Joint& joint = *kv.second;
    if (joint.parent_link_name != "base_link" ||
        joint.child_link_name.find("flipper") == std::string::npos) {
      continue;
    }
    FoundFlipper f = readFlipper(model, joint);
    found[static_cast<int>(f.params.end)][f.params.y > 0.0 ? 0 : 1].push_back(f);
  }
  vehicle->flippers.clear();
  int count = 0;
  for (auto& end : found)
    for (auto& side : end)
      count += static_cast<int>(side.size());
  if (count == 0) return;
  for (auto& end : found) {
    if (end[0].size() != 1 || end[1].size() != 1)
      fail("URDF " + urdf_path + " needs exactly four flippers (front/rear, left/right) or none");
    if (!sameFlipper(end[0][0].params, end[1][0].params))
      fail("URDF flippers " + end[0][0].name + " and " + end[1][0].name +
           " do not mirror each other");
    vehicle->flippers.push_back(end[0][0].params);
  }
}

}  // namespace

void applyUrdf(const std::string& urdf_path, VehicleParams* vehicle) {
  if (!std::filesystem::exists(urdf_path)) fail("URDF not found: " + urdf_path);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_path);
  if (!model) fail("cannot parse URDF " + urdf_path);
  urdf::LinkConstSharedPtr base = model->getLink("base_link");
  if (!base || !base->collision || !base->collision->geometry ||
      base->collision->geometry->type != urdf::Geometry::BOX) {
    fail("URDF " + urdf_path + ": base_link needs a box collision (the chassis)");
  }
  const auto* box = dynamic_cast<const urdf::Box*>(base->collision->geometry.get());
  vehicle->chassis_length = box->dim.x;
  vehicle->chassis_width = box->dim.y;
  vehicle->chassis_height = box->dim.z;
  vehicle->chassis_z = base->collision->origin.position.z;
  if (base->inertial) vehicle->chassis_mass = base->inertial->mass;

  struct Found {
    WheelParams wheel;
    double y;
    std::string name;
  };
  std::vector<Found> left, right;
  for (const auto& kv : model->joints_) {
    const urdf::JointSharedPtr& joint = kv.second;
    if (joint->parent_link_name != "base_link") continue;
    bool is_wheel = false;
    const WheelRole role = roleOf(joint->child_link_name, &is_wheel);
    if (!is_wheel) continue;
    urdf::LinkConstSharedPtr link = model->getLink(joint->child_link_name);
    if (!link->collision || !link->collision->geometry ||
        link->collision->geometry->type != urdf::Geometry::CYLINDER) {
      fail("URDF wheel " + link->name + " needs a cylinder collision");
    }
    const auto* cyl = dynamic_cast<const urdf::Cylinder*>(link->collision->geometry.get());
    const urdf::Vector3& o = joint->parent_to_joint_origin_transform.position;
    Found f;
    f.wheel.role = role;
    f.wheel.x = o.x;
    f.wheel.z = o.z;
    f.wheel.radius = cyl->radius;
    f.wheel.mass = link->inertial ? link->inertial->mass : 1.0;
    f.y = o.y;
    f.name = link->name;
    (o.y > 0.0 ? left : right).push_back(f);
  }
  if (left.empty())
    fail("URDF " + urdf_path +
         " has no track wheels (links named *sprocket*, *idler*, *road_wheel*)");
  if (left.size() != right.size()) fail("URDF left and right tracks have different wheel counts");
  auto byX = [](const Found& a, const Found& b) { return a.wheel.x < b.wheel.x; };
  std::sort(left.begin(), left.end(), byX);
  std::sort(right.begin(), right.end(), byX);
  vehicle->wheels.clear();
  for (size_t i = 0; i < left.size(); ++i) {
    const WheelParams& l = left[i].wheel;
    const WheelParams& r = right[i].wheel;
    if (std::abs(l.x - r.x) > 1e-6 || std::abs(l.z - r.z) > 1e-6 ||
        std::abs(left[i].y + right[i].y) > 1e-6 || l.role != r.role ||
        std::abs(l.radius - r.radius) > 1e-9) {
      fail("URDF wheels " + left[i].name + " and " + right[i].name + " do not mirror each other");
    }
    if (std::abs(left[i].y - left.front().y) > 1e-6)
      fail("URDF wheels of one track must share one y");
    vehicle->wheels.push_back(l);
  }
  vehicle->track_y = left.front().y;
  applyUrdfFlippers(*model, urdf_path, vehicle);
}

RobotLimits geometryLimits(const VehicleParams& v, RobotLimits capabilities) {
  // Outer belt surface: wheel radius plus plate and grouser.
  const double belt = v.track.element_thickness + v.track.grouser_height;
  double x_min = -0.5 * v.chassis_length, x_max = 0.5 * v.chassis_length;
  double y_max = std::max(0.5 * v.chassis_width, v.track_y + 0.5 * v.track.width);
  double z_max = v.chassis_z + 0.5 * v.chassis_height;
  auto cover = [&](double x, double z, double r) {
    x_min = std::min(x_min, x - r);
    x_max = std::max(x_max, x + r);
    z_max = std::max(z_max, z + r);
  };
  for (const WheelParams& w : v.wheels)
    cover(w.x, w.z, w.radius + belt);
  for (const FlipperParams& f : v.flippers) {
    const double a = f.end == FlipperEnd::kFront ? v.flipper.default_front : v.flipper.default_rear;
    const double d = f.direction();
    const double dx = f.tip_x - f.pivot_x, dz = f.tip_z - f.pivot_z;
    // A positive angle raises the tip: the tip turns about the axle towards +z.
    const double tx = dx * std::cos(a) - d * dz * std::sin(a);
    const double tz = d * dx * std::sin(a) + dz * std::cos(a);
    cover(f.pivot_x, f.pivot_z, f.base_radius + belt);
    cover(f.pivot_x + tx, f.pivot_z + tz, f.tip_radius + belt);
    y_max = std::max(y_max, std::abs(f.y) + 0.5 * f.width);
  }
  capabilities.footprint_length = x_max - x_min;
  capabilities.footprint_width = 2.0 * y_max;
  capabilities.min_clearance = z_max + v.groundOffset();
  capabilities.underbody_clearance = v.chassis_z - 0.5 * v.chassis_height + v.groundOffset();
  capabilities.underbody_radius = 0.5 * std::hypot(v.chassis_length, v.chassis_width);
  capabilities.underbody_length = v.chassis_length;
  capabilities.underbody_width = v.chassis_width;
  return capabilities;
}

RobotConfig loadRobotConfig(const std::string& yaml_path, const std::string& urdf_path) {
  RobotYaml file;
  robotFields().read(loadYamlFile(yaml_path), "", yaml_path, &file);
  RobotConfig& cfg = file.config;
  std::string urdf = urdf_path;
  if (urdf.empty() && !file.urdf.empty()) {
    urdf = (std::filesystem::path(yaml_path).parent_path() / file.urdf).lexically_normal().string();
  }
  if (!urdf.empty()) applyUrdf(urdf, &cfg.vehicle);
  validate(cfg.vehicle);
  validate(cfg.world);
  cfg.limits = geometryLimits(cfg.vehicle, file.limits.capabilities);
  if (file.limits.footprint_length) cfg.limits.footprint_length = *file.limits.footprint_length;
  if (file.limits.footprint_width) cfg.limits.footprint_width = *file.limits.footprint_width;
  if (file.limits.min_clearance) cfg.limits.min_clearance = *file.limits.min_clearance;
  if (file.limits.underbody_clearance) {
    cfg.limits.underbody_clearance = *file.limits.underbody_clearance;
  }
  if (file.limits.underbody_radius) cfg.limits.underbody_radius = *file.limits.underbody_radius;
  if (file.limits.underbody_length || file.limits.underbody_width) {
    cfg.limits.underbody_length = file.limits.underbody_length.value_or(0.0);
    cfg.limits.underbody_width = file.limits.underbody_width.value_or(0.0);
  } else if (file.limits.underbody_radius) {
    // A radius set alone is the disc it names, not the URDF chassis' rectangle.
    cfg.limits.underbody_length = 0.0;
    cfg.limits.underbody_width = 0.0;
  }
  validate(cfg.limits, yaml_path.c_str());
  return cfg;
}

}  // namespace tracked_planner::physics
