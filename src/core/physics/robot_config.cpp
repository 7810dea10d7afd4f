#include "tracked_planner/physics/robot_config.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include "tracked_planner/common/status.h"

namespace tracked_planner::physics {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw Error(Status::kInvalidInput, what);
}

// Reads the keys of a YAML mapping into fields, rejecting unknown keys and wrong types.
class Reader {
 public:
  Reader(const YAML::Node& node, std::string where) : node_(node), where_(std::move(where)) {
    if (node_ && !node_.IsMap()) fail(where_ + " must be a mapping");
  }
  template <typename T>
  void get(const std::string& key, T* value) {
    known_.insert(key);
    if (!node_ || !node_[key]) return;
    try {
      *value = node_[key].as<T>();
    } catch (const YAML::Exception&) {
      fail(where_ + "." + key + " has the wrong type");
    }
  }
  YAML::Node child(const std::string& key) {
    known_.insert(key);
    return node_ ? node_[key] : YAML::Node();
  }
  void finish() const {
    if (!node_) return;
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!known_.count(key)) fail("unknown key " + where_ + "." + key);
    }
  }

 private:
  YAML::Node node_;
  std::string where_;
  std::set<std::string> known_;
};

void readMaterial(const YAML::Node& node, const std::string& where, ContactMaterial* m) {
  Reader r(node, where);
  r.get("mu", &m->mu);
  r.get("mu2", &m->mu2);
  r.get("soft_erp", &m->soft_erp);
  r.get("soft_cfm", &m->soft_cfm);
  r.get("slip1", &m->slip1);
  r.finish();
}

WheelRole roleOf(const std::string& name, bool* ok) {
  *ok = true;
  if (name.find("sprocket") != std::string::npos) return WheelRole::kSprocket;
  if (name.find("idler") != std::string::npos) return WheelRole::kIdler;
  if (name.find("road_wheel") != std::string::npos) return WheelRole::kRoadWheel;
  *ok = false;
  return WheelRole::kRoadWheel;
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
}

RobotConfig loadRobotConfig(const std::string& yaml_path, const std::string& urdf_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    fail("cannot read robot config " + yaml_path + ": " + e.what());
  }
  RobotConfig cfg;
  Reader top(root, "robot");
  std::string urdf_rel;
  top.get("urdf", &urdf_rel);
  {
    Reader t(top.child("track"), "track");
    TrackParams& p = cfg.vehicle.track;
    t.get("element_count", &p.element_count);
    t.get("element_length", &p.element_length);
    t.get("element_thickness", &p.element_thickness);
    t.get("grouser_height", &p.grouser_height);
    t.get("grouser_thickness", &p.grouser_thickness);
    t.get("width", &p.width);
    t.get("element_mass", &p.element_mass);
    t.get("track_body_mass", &p.track_body_mass);
    t.get("max_speed", &p.max_speed);
    t.get("max_torque", &p.max_torque);
    t.get("max_acceleration", &p.max_acceleration);
    t.get("max_backbend", &p.max_backbend);
    t.get("tension", &p.tension);
    t.get("tensioner_stiffness", &p.tensioner_stiffness);
    t.get("tensioner_damping", &p.tensioner_damping);
    t.finish();
  }
  {
    Reader w(top.child("world"), "world");
    WorldSettings& s = cfg.world;
    w.get("step", &s.step);
    w.get("iterations", &s.iterations);
    w.get("surface_iterations", &s.surface_iterations);
    w.get("chain_substeps", &s.chain_substeps);
    w.get("erp", &s.erp);
    w.get("cfm", &s.cfm);
    w.get("gravity", &s.gravity);
    w.get("surface_layer", &s.surface_layer);
    w.get("max_correcting_vel", &s.max_correcting_vel);
    w.get("max_contacts_per_geom", &s.max_contacts_per_geom);
    w.get("settle_time", &s.settle_time);
    w.get("deterministic", &s.deterministic);
    w.get("belt_slip", &s.belt_slip);
    Reader m(w.child("materials"), "world.materials");
    readMaterial(m.child("track_terrain"), "world.materials.track_terrain", &s.track_terrain);
    readMaterial(m.child("wheel_track"), "world.materials.wheel_track", &s.wheel_track);
    readMaterial(m.child("sprocket_link"), "world.materials.sprocket_link", &s.sprocket_link);
    readMaterial(m.child("chassis_terrain"), "world.materials.chassis_terrain", &s.chassis_terrain);
    readMaterial(m.child("default"), "world.materials.default", &s.default_material);
    m.finish();
    w.finish();
  }
  top.finish();
  std::string urdf = urdf_path;
  if (urdf.empty() && !urdf_rel.empty()) {
    urdf = (std::filesystem::path(yaml_path).parent_path() / urdf_rel).lexically_normal().string();
  }
  if (!urdf.empty()) applyUrdf(urdf, &cfg.vehicle);
  validateVehicleParams(cfg.vehicle);
  validateWorldSettings(cfg.world);
  return cfg;
}

}  // namespace tracked_planner::physics
