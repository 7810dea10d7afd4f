#include "tracked_planner/physics/vehicle_params.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/track_path.h"

namespace tracked_planner::physics {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw Error(Status::kInvalidInput, "bad vehicle parameters: " + what);
}

void requirePositive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream msg;
    msg << name << " must be positive and finite (got " << value << ")";
    fail(msg.str());
  }
}

void validateFlippers(const VehicleParams& p) {
  if (p.flippers.empty()) return;
  if (p.flippers.size() != 2 || p.flippers[0].end != FlipperEnd::kFront ||
      p.flippers[1].end != FlipperEnd::kRear) {
    fail("flippers must be one front and one rear pair");
  }
  const FlipperDrive& d = p.flipper;
  if (d.element_count < 4 || d.element_count > 1000) {
    fail("flipper element_count must be in [4, 1000] (got " + std::to_string(d.element_count) +
         ")");
  }
  requirePositive(d.element_mass, "flipper element_mass");
  if (!std::isfinite(d.tension) || d.tension < 0.0) fail("flipper tension must be >= 0");
  if (!std::isfinite(d.tensioner_stiffness)) fail("flipper tensioner_stiffness must be finite");
  requirePositive(d.max_torque, "flipper max_torque");
  requirePositive(d.max_speed, "flipper max_speed");
  requirePositive(d.servo_gain, "flipper servo_gain");
  const double half_plate = 0.5 * p.track.element_thickness;
  for (const FlipperParams& f : p.flippers) {
    const std::string name = f.end == FlipperEnd::kFront ? "front flipper " : "rear flipper ";
    for (double v : {f.pivot_x, f.pivot_z, f.tip_x, f.tip_z}) {
      if (!std::isfinite(v)) fail(name + "position must be finite");
    }
    requirePositive(f.base_radius, (name + "base radius").c_str());
    requirePositive(f.tip_radius, (name + "tip radius").c_str());
    requirePositive(f.width, (name + "width").c_str());
    requirePositive(f.mass, (name + "mass").c_str());
    if ((f.tip_x - f.pivot_x) * f.direction() <= 0.0)
      fail(name + "must point away from the body (tip beyond its axle)");
    if (f.length() <= f.base_radius + f.tip_radius + p.track.element_thickness)
      fail(name + "wheels overlap");
    if (!(f.lower < f.upper) || f.lower < -M_PI || f.upper > M_PI) {
      fail(name + "limits must satisfy -pi <= lower < upper <= pi");
    }
    const double defaults = f.end == FlipperEnd::kFront ? d.default_front : d.default_rear;
    if (!(defaults >= f.lower && defaults <= f.upper))
      fail(name + "default target lies outside its limits");
    if (f.y - 0.5 * f.width < p.track_y + 0.5 * p.track.width - 1e-9)
      fail(name + "overlaps its main track (y - width/2 < track_y + track width/2)");
    const TrackPath path({Eigen::Vector2d(f.pivot_x, f.pivot_z), Eigen::Vector2d(f.tip_x, f.tip_z)},
                         {f.base_radius + half_plate, f.tip_radius + half_plate});
    const double pitch = path.length() / d.element_count;
    if (pitch > 1.2 * (f.tip_radius + half_plate))
      fail(name + "has too few elements: the chain pitch is too long to wrap its tip wheel");
    if (p.track.grouser_thickness > 0.95 * pitch)
      fail(name + "chain pitch is shorter than the grouser thickness");
  }
}

}  // namespace

std::string toString(WheelRole role) {
  switch (role) {
    case WheelRole::kSprocket:
      return "sprocket";
    case WheelRole::kIdler:
      return "idler";
    case WheelRole::kRoadWheel:
      return "road_wheel";
  }
  return "road_wheel";
}

double FlipperParams::length() const {
  return std::hypot(tip_x - pivot_x, tip_z - pivot_z);
}

const char* flipperName(int index) {
  static const char* const kNames[] = {"front_left", "front_right", "rear_left", "rear_right"};
  return index >= 0 && index < 4 ? kNames[index] : "flipper";
}

double VehicleParams::pitchRadius() const {
  return (wheels.empty() ? 0.0 : wheels.front().radius) + 0.5 * track.element_thickness;
}

double VehicleParams::groundOffset() const {
  double min_z = std::numeric_limits<double>::infinity();
  for (const WheelParams& w : wheels)
    min_z = std::min(min_z, w.z);
  return -min_z + pitchRadius() + 0.5 * track.element_thickness + track.grouser_height;
}

double VehicleParams::trackHeight() const {
  double min_z = std::numeric_limits<double>::infinity();
  double max_z = -min_z;
  for (const WheelParams& w : wheels) {
    min_z = std::min(min_z, w.z);
    max_z = std::max(max_z, w.z);
  }
  return max_z - min_z +
         2.0 * (pitchRadius() + 0.5 * track.element_thickness + track.grouser_height);
}

void validate(const VehicleParams& p) {
  requirePositive(p.chassis_length, "chassis_length");
  requirePositive(p.chassis_width, "chassis_width");
  requirePositive(p.chassis_height, "chassis_height");
  requirePositive(p.chassis_mass, "chassis_mass");
  if (!std::isfinite(p.chassis_z)) fail("chassis_z must be finite");
  requirePositive(p.track_y, "track_y");
  const TrackParams& t = p.track;
  if (t.element_count < 4 || t.element_count > 1000) {
    fail("track element_count must be in [4, 1000] (got " + std::to_string(t.element_count) + ")");
  }
  requirePositive(t.element_thickness, "track element_thickness");
  if (!std::isfinite(t.grouser_height) || t.grouser_height < 0.0)
    fail("grouser_height must be >= 0");
  requirePositive(t.grouser_thickness, "track grouser_thickness");
  requirePositive(t.width, "track width");
  requirePositive(t.element_mass, "track element_mass");
  requirePositive(t.track_body_mass, "track track_body_mass");
  requirePositive(t.max_speed, "track max_speed");
  requirePositive(t.max_torque, "track max_torque");
  if (!std::isfinite(t.tension) || t.tension < 0.0) fail("track tension must be >= 0");
  if (!std::isfinite(t.max_acceleration) || t.max_acceleration < 0.0)
    fail("track max_acceleration must be >= 0");
  if (!std::isfinite(t.max_backbend) || t.max_backbend < 0.0 || t.max_backbend > 1.5) {
    fail("track max_backbend must be in [0, 1.5] rad");
  }
  if (!std::isfinite(t.tensioner_stiffness) || t.tensioner_stiffness < 0.0)
    fail("track tensioner_stiffness must be >= 0");
  if (!std::isfinite(t.tensioner_damping) || t.tensioner_damping < 0.0)
    fail("track tensioner_damping must be >= 0");
  requirePositive(t.tensioner_travel, "track tensioner_travel");
  if (!std::isfinite(t.wheel_clearance) || std::abs(t.wheel_clearance) > 0.01)
    fail("track wheel_clearance must be within +/- 0.01 m");
  if (!std::isfinite(t.element_length) || t.element_length < 0.0) {
    fail("track element_length must be >= 0 (0 = automatic)");
  }
  if (p.track_y - 0.5 * t.width < 0.5 * p.chassis_width - 1e-9) {
    fail("tracks overlap the chassis (track_y - width/2 < chassis_width/2)");
  }
  int sprockets = 0;
  int idlers = 0;
  for (const WheelParams& w : p.wheels) {
    if (!std::isfinite(w.x) || !std::isfinite(w.z)) fail("wheel position must be finite");
    if (!std::isfinite(w.radius) || w.radius <= 0.0) {
      std::ostringstream msg;
      msg << toString(w.role) << " radius must be positive (got " << w.radius << ")";
      fail(msg.str());
    }
    requirePositive(w.mass, "wheel mass");
    if (std::abs(w.radius - p.wheels.front().radius) > 1e-9) {
      fail("all track wheels must share one radius (the chain wraps them all)");
    }
    sprockets += w.role == WheelRole::kSprocket;
    idlers += w.role == WheelRole::kIdler;
  }
  if (sprockets != 1)
    fail("a track needs exactly one sprocket (got " + std::to_string(sprockets) + ")");
  if (idlers < 1) fail("a track needs at least one idler");
  const double radius = p.wheels.front().radius;
  std::vector<Eigen::Vector2d> centres;
  for (const WheelParams& w : p.wheels)
    centres.emplace_back(w.x, w.z);
  const TrackPath path(centres, p.pitchRadius());
  for (size_t i = 0; i < centres.size(); ++i) {
    for (size_t j = i + 1; j < centres.size(); ++j) {
      if ((centres[i] - centres[j]).norm() < 2.0 * radius) fail("track wheels overlap");
    }
  }
  const double pitch = path.length() / t.element_count;
  const double length = t.element_length > 0.0 ? t.element_length : 0.95 * pitch;
  if (length > 2.0 * M_PI * radius) fail("element longer than the wheel circumference");
  if (length > pitch * 1.0001) {
    std::ostringstream msg;
    msg << "element_length " << length << " exceeds the chain pitch " << pitch << " (track loop "
        << path.length() << " m / " << t.element_count << " elements)";
    fail(msg.str());
  }
  if (pitch > 1.2 * p.pitchRadius())
    fail("too few elements: the chain pitch is too long to wrap the wheels");
  if (t.grouser_thickness > length) fail("grouser_thickness exceeds the element length");
  validateFlippers(p);
}

}  // namespace tracked_planner::physics
