#include "tracked_planner/physics/vehicle_model.h"

#include <algorithm>
#include <cmath>

#include "tracked_planner/common/status.h"

namespace tracked_planner::physics {
namespace {

constexpr double kFlipperStopMargin = 0.005;  // rad

}  // namespace

std::string toString(ModelType model) {
  return model == ModelType::kChain ? "chain" : "surface";
}

ModelType modelTypeFromString(const std::string& word) {
  if (word == "chain") return ModelType::kChain;
  if (word == "surface") return ModelType::kSurface;
  throw Error(Status::kInvalidInput,
              "unknown track model '" + word + "' (expected chain or surface)");
}

VehicleModel::VehicleModel(OdeWorld& world, OctreeTerrain& terrain, const VehicleParams& params)
    : world_(world), terrain_(terrain), params_(params) {
  validate(params_);
  contact_buffer_.resize(64);
}

dBodyID VehicleModel::addBody(const Eigen::Isometry3d& pose, const dMass& m) {
  dBodyID body = dBodyCreate(world_.world());
  dBodySetMass(body, &m);
  const Eigen::Vector3d& t = pose.translation();
  dBodySetPosition(body, t.x(), t.y(), t.z());
  const Eigen::Quaterniond q(pose.rotation());
  const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(body, dq);
  dBodySetGyroscopicMode(body, 1);
  bodies_.push_back(body);
  rest_.push_back(pose);
  flipper_of_body_.push_back(building_flipper_);
  return body;
}

dGeomID VehicleModel::addBox(dBodyID body, const Eigen::Vector3d& size,
                             const Eigen::Vector3d& offset) {
  dGeomID geom = dCreateBox(world_.space(), size.x(), size.y(), size.z());
  dGeomSetBody(geom, body);
  if (!offset.isZero()) dGeomSetOffsetPosition(geom, offset.x(), offset.y(), offset.z());
  geoms_.push_back(geom);
  return geom;
}

dGeomID VehicleModel::addCylinder(dBodyID body, double radius, double length) {
  dGeomID geom = dCreateCylinder(world_.space(), radius, length);
  dGeomSetBody(geom, body);
  geoms_.push_back(geom);
  return geom;
}

void VehicleModel::buildChassisAndFrames(double frame_mass, bool merge_frames) {
  const VehicleParams& p = params_;
  double x0 = 1e9, x1 = -1e9, z0 = 1e9, z1 = -1e9;
  for (const WheelParams& w : p.wheels) {
    x0 = std::min(x0, w.x);
    x1 = std::max(x1, w.x);
    z0 = std::min(z0, w.z);
    z1 = std::max(z1, w.z);
  }
  const Eigen::Vector3d frame_size(std::max(0.1, x1 - x0), p.track.width, std::max(0.05, z1 - z0));
  dMass m;
  dMassSetBoxTotal(&m, p.chassis_mass, p.chassis_length, p.chassis_width, p.chassis_height);
  if (merge_frames) {
    // Side frames lumped into the chassis body: their mass moves the inertia, not the origin
    // (the two frames are symmetric, so the centre of mass stays at base_link).
    for (int side = 0; side < 2; ++side) {
      dMass fm;
      dMassSetBoxTotal(&fm, frame_mass, frame_size.x(), frame_size.y(), frame_size.z());
      dMassTranslate(&fm, 0.0, sideSign(side) * p.track_y, 0.0);
      dMassAdd(&m, &fm);
    }
    m.c[0] = m.c[1] = m.c[2] = 0.0;
  }
  chassis_ = addBody(Eigen::Isometry3d::Identity(), m);
  chassis_geom_ =
      addBox(chassis_, Eigen::Vector3d(p.chassis_length, p.chassis_width, p.chassis_height),
             Eigen::Vector3d(0.0, 0.0, p.chassis_z));
  for (int side = 0; side < 2; ++side) {
    if (merge_frames) {
      frame_[side] = chassis_;
      continue;
    }
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.0, sideSign(side) * p.track_y, 0.0);
    dMass fm;
    dMassSetBoxTotal(&fm, frame_mass, frame_size.x(), frame_size.y(), frame_size.z());
    frame_[side] = addBody(pose, fm);
    // The side frame is rigid with the chassis.
    dJointID fixed = dJointCreateFixed(world_.world(), nullptr);
    dJointAttach(fixed, frame_[side], chassis_);
    dJointSetFixed(fixed);
  }
}

void VehicleModel::addFlipper(int index, double mass) {
  const FlipperParams& f = params_.flippers[index / 2];
  const double y = sideSign(index % 2) * f.y;
  Flipper flipper;
  flipper.params = &f;
  flipper.target =
      f.end == FlipperEnd::kFront ? params_.flipper.default_front : params_.flipper.default_rear;
  flipper.rest.translation() =
      Eigen::Vector3d(0.5 * (f.pivot_x + f.tip_x), y, 0.5 * (f.pivot_z + f.tip_z));
  dMass m;
  dMassSetBoxTotal(&m, mass, f.length(), f.width, 2.0 * f.base_radius);
  building_flipper_ = index;
  flipper.body = addBody(flipper.rest, m);
  building_flipper_ = -1;
  flipper.hinge = dJointCreateHinge(world_.world(), nullptr);
  dJointAttach(flipper.hinge, flipper.body, chassis_);
  dJointSetHingeAnchor(flipper.hinge, f.pivot_x, y, f.pivot_z);
  // About -y a positive angle turns +x towards +z: the front tip rises; about +y the rear's.
  dJointSetHingeAxis(flipper.hinge, 0.0, -f.direction(), 0.0);
  dJointSetHingeParam(flipper.hinge, dParamLoStop, f.lower);
  dJointSetHingeParam(flipper.hinge, dParamHiStop, f.upper);
  dJointSetHingeParam(flipper.hinge, dParamFMax, params_.flipper.max_torque);
  dJointSetHingeParam(flipper.hinge, dParamVel, 0.0);
  flippers_.push_back(flipper);
  dJointSetFeedback(flippers_.back().hinge, &flippers_.back().feedback);
}

Eigen::Isometry3d VehicleModel::flipperMotion(int index, double angle) const {
  const FlipperParams& f = *flippers_[index].params;
  const Eigen::Vector3d pivot(f.pivot_x, 0.0, f.pivot_z);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translate(pivot);
  motion.rotate(Eigen::AngleAxisd(angle, Eigen::Vector3d(0.0, -f.direction(), 0.0)));
  motion.translate(-pivot);
  return motion;
}

void VehicleModel::setFlipperTarget(int index, double angle) {
  if (!std::isfinite(angle)) return;
  // The servo holds a target just inside the stops: driven into a stop it bounces off it.
  const FlipperParams& f = *flippers_[index].params;
  flippers_[index].target =
      std::clamp(angle, f.lower + kFlipperStopMargin, f.upper - kFlipperStopMargin);
}

double VehicleModel::flipperAngle(int index) const {
  return dJointGetHingeAngle(flippers_[index].hinge);
}

double VehicleModel::flipperTorque(int index) const {
  const Flipper& f = flippers_[index];
  dVector3 axis, anchor;
  dJointGetHingeAxis(f.hinge, axis);
  dJointGetHingeAnchor(f.hinge, anchor);
  // ODE reports the torque about the flipper's centre of mass; about the axle it is that minus
  // the moment of the joint force applied at the axle.
  const Eigen::Vector3d r = Eigen::Vector3d(anchor[0], anchor[1], anchor[2]) - bodyPosition(f.body);
  const Eigen::Vector3d force(f.feedback.f1[0], f.feedback.f1[1], f.feedback.f1[2]);
  const Eigen::Vector3d torque(f.feedback.t1[0], f.feedback.t1[1], f.feedback.t1[2]);
  return (torque - r.cross(force)).dot(Eigen::Vector3d(axis[0], axis[1], axis[2]));
}

void VehicleModel::driveFlippers() {
  const double gain = params_.flipper.servo_gain;
  const double limit = params_.flipper.max_speed;
  for (const Flipper& f : flippers_) {
    const double error = f.target - dJointGetHingeAngle(f.hinge);
    dJointSetHingeParam(f.hinge, dParamVel, std::clamp(gain * error, -limit, limit));
  }
}

void VehicleModel::rampSetpoints() {
  const double a = params_.track.max_acceleration;
  for (int side = 0; side < 2; ++side) {
    if (a <= 0.0) {
      setpoint_[side] = speed_[side];
      continue;
    }
    const double dv = a * world_.settings().step;
    setpoint_[side] = std::clamp(speed_[side], setpoint_[side] - dv, setpoint_[side] + dv);
  }
}

int VehicleModel::terrainContacts(dGeomID geom) {
  const int max = static_cast<int>(contact_buffer_.size());
  return dCollide(geom, terrain_.geom(), max, contact_buffer_.data(), sizeof(dContactGeom));
}

void VehicleModel::addTerrainContacts(int count, dBodyID body, const ContactMaterial& material,
                                      const Eigen::Vector3d* axis_world, double motion) {
  for (int i = 0; i < count; ++i) {
    const dContactGeom& g = contact_buffer_[i];
    if (axis_world) {
      const Eigen::Vector3d n(g.normal[0], g.normal[1], g.normal[2]);
      Eigen::Vector3d t = *axis_world - axis_world->dot(n) * n;
      const double len = t.norm();
      if (len > 1e-3) {
        t /= len;
        world_.addContact(g, body, nullptr, material, &t, motion * axis_world->dot(t));
        continue;
      }
    }
    world_.addContact(g, body, nullptr, material);
  }
}

}  // namespace tracked_planner::physics
