#include "tracked_planner/physics/simulation.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "tracked_planner/common/plane_fit.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/chain_track_model.h"
#include "tracked_planner/physics/octree_terrain.h"
#include "tracked_planner/physics/ode_world.h"
#include "tracked_planner/physics/surface_track_model.h"

namespace tracked_planner::physics {
namespace {

constexpr size_t kHeader = Simulation::kSnapshotHeader;
constexpr size_t kPerBody = Simulation::kSnapshotPerBody;
// A flipper this close to a joint stop (rad) is reported as at its limit.
constexpr double kFlipperLimitMargin = 0.01;
// How far (m) placeRobot() raises a level start pose that penetrates the terrain, and in what
// steps. 0.2 m lets the default robot start at the foot of a 0.25 m step facing it; a start
// deeper inside the terrain stays invalid.
constexpr double kMaxStartLift = 0.2;
constexpr double kStartLiftStep = 0.01;
// Deeper penetration (m) than this of a robot geom makes a start pose "inside the terrain".
constexpr double kMaxStartPenetration = 0.02;
// Steepest fitted plane (rad) a start pose is tilted to when the level pose does not fit.
constexpr double kMaxStartTilt = 50.0 * M_PI / 180.0;

[[noreturn]] void invalidStart(const std::string& what) {
  throw Error(Status::kInvalidStart, what);
}

// The plane z = c + g.x (px - x) + g.y (py - y), as (c, g.x, g.y), fitted by least squares to
// the terrain tops (an occupied voxel with a free one above) under the rectangle
// [u0, u1] x [v0, v1] of the robot frame at (x, y, yaw), within `reach` of ground_z vertically.
std::optional<Eigen::Vector3d> footprintPlane(const OctreeTerrain& terrain, double x, double y,
                                              double ground_z, double yaw, double u0, double u1,
                                              double v0, double v1, double reach) {
  const double res = terrain.tree().getResolution();
  const double c = std::cos(yaw), s = std::sin(yaw);
  PlaneFit fit;
  const int nu = std::max(1, static_cast<int>(std::ceil((u1 - u0) / res)));
  const int nv = std::max(1, static_cast<int>(std::ceil((v1 - v0) / res)));
  for (int i = 0; i <= nu; ++i) {
    for (int j = 0; j <= nv; ++j) {
      const double u = u0 + (u1 - u0) * i / nu, v = v0 + (v1 - v0) * j / nv;
      const double dx = c * u - s * v, dy = s * u + c * v;
      bool free_above = !terrain.occupied({x + dx, y + dy, ground_z + reach + res});
      for (double z = ground_z + reach; z >= ground_z - reach; z -= res) {
        const bool occ = terrain.occupied({x + dx, y + dy, z});
        if (occ && free_above) {
          fit.add(dx, dy, res * std::floor(z / res) + res);  // the voxel's top face
          break;
        }
        free_above = !occ;
      }
    }
  }
  return fit.solve();
}

}  // namespace

Simulation::Simulation(std::shared_ptr<const octomap::OcTree> map, const VehicleParams& vehicle,
                       ModelType model, const WorldSettings& world)
    : vehicle_(vehicle), settings_(world), model_type_(model) {
  if (!map) throw Error(Status::kInvalidInput, "simulation needs a map");
  validate(vehicle_);
  validate(settings_);
  // The chain may integrate in substeps: its world (and so its planar rows, tensioner and drive
  // ramp, which read the world's step) runs at step / chain_substeps, with ERP/CFM rescaled to
  // the stiffness and damping they mean at the full step.
  substeps_ = model == ModelType::kChain ? settings_.chain_substeps : 1;
  WorldSettings own = settings_;
  if (model == ModelType::kChain && settings_.chain_erp > 0.0) own.erp = settings_.chain_erp;
  world_ = std::make_unique<OdeWorld>(substepSettings(own, substeps_));
  terrain_ = std::make_unique<OctreeTerrain>(std::move(map), world_->space());
  terrain_->setMaxContacts(settings_.max_contacts_per_geom);
  // The chain's link-sized geoms fall into the holes a dropped face leaves; the surface model's
  // belt is the smooth surface over them, and a kept riser face stops it (docs/architecture.md).
  terrain_->setKeepExposedFaces(settings_.terrain_exposed_faces && model == ModelType::kChain);
  terrain_->setFineLeafNormals(settings_.terrain_fine_normals);
  if (model == ModelType::kChain) {
    vehicle_model_ = std::make_unique<ChainTrackModel>(*world_, *terrain_, vehicle_);
  } else {
    // The belt is long and flat: against a floor of leaves, every seam it spans split its line
    // and face contacts into more (arbitrary) points and more collider calls.
    terrain_->setMergeCoplanarLeaves(true);
    vehicle_model_ = std::make_unique<SurfaceTrackModel>(*world_, *terrain_, vehicle_);
    dWorldSetQuickStepNumIterations(world_->world(), settings_.surface_iterations);
  }
}

Simulation::~Simulation() {
  // Bodies and joints go with the world, geoms with the space; the terrain geom first.
  vehicle_model_.reset();
  terrain_.reset();
  world_.reset();
}

void Simulation::setBaseline(const Eigen::Isometry3d& base) {
  const auto& bodies = vehicle_model_->bodies();
  const auto& rest = vehicle_model_->restPoses();
  const auto& flipper_of = vehicle_model_->flipperOfBody();
  std::vector<Eigen::Isometry3d> motions;
  for (int f = 0; f < vehicle_model_->flipperCount(); ++f)
    motions.push_back(vehicle_model_->flipperMotion(f, vehicle_model_->flipperTarget(f)));
  for (size_t i = 0; i < bodies.size(); ++i) {
    const Eigen::Isometry3d pose =
        flipper_of[i] < 0 ? base * rest[i] : base * motions[flipper_of[i]] * rest[i];
    const Eigen::Vector3d& t = pose.translation();
    dBodySetPosition(bodies[i], t.x(), t.y(), t.z());
    const Eigen::Quaterniond q(pose.rotation());
    const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
    dBodySetQuaternion(bodies[i], dq);
    dBodySetLinearVel(bodies[i], 0.0, 0.0, 0.0);
    dBodySetAngularVel(bodies[i], 0.0, 0.0, 0.0);
    dBodySetForce(bodies[i], 0.0, 0.0, 0.0);
    dBodySetTorque(bodies[i], 0.0, 0.0, 0.0);
  }
  vehicle_model_->clearSolverState();
}

void Simulation::placeRobot(double x, double y, double ground_z, double yaw) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(ground_z) || !std::isfinite(yaw)) {
    invalidStart("start pose is not finite");
  }
  Eigen::Vector3d lo, hi;
  terrain_->bounds(&lo, &hi);
  if (x < lo.x() || x > hi.x() || y < lo.y() || y > hi.y()) {
    std::ostringstream msg;
    msg << "start (" << x << ", " << y << ") is off the map [" << lo.x() << ", " << hi.x()
        << "] x [" << lo.y() << ", " << hi.y() << "]";
    invalidStart(msg.str());
  }
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // Deepest penetration of any robot geom into the terrain at the current baseline.
  std::vector<dContactGeom> contacts(16);
  const auto deepest = [&] {
    double depth = 0.0;
    for (dGeomID g : vehicle_model_->geoms()) {
      const int n = dCollide(g, terrain_->geom(), 16, contacts.data(), sizeof(dContactGeom));
      for (int i = 0; i < n; ++i)
        depth = std::max(depth, static_cast<double>(contacts[i].depth));
    }
    return depth;
  };
  // A level pose that penetrates (terrain higher than the placed height under the footprint:
  // a step's edge, a bump of a scan) is raised until it does not and the robot drops from there
  // while settling, as a robot put down there would come to rest.
  const auto lifted = [&](const Eigen::Vector3d& contact, const Eigen::Matrix3d& rotation,
                          bool tilted) {
    base.linear() = rotation;
    // A level pose sums its height as it always did (exactly UnitZ): the same start to the bit.
    const Eigen::Vector3d up = tilted ? Eigen::Vector3d(rotation.col(2)) : Eigen::Vector3d::UnitZ();
    for (double lift = 0.0; lift <= kMaxStartLift + 1e-9; lift += kStartLiftStep) {
      // A few millimetres of clearance so a correct start does not begin in penetration.
      base.translation() =
          Eigen::Vector3d(contact.x() + up.x() * (vehicle_.groundOffset() + 0.005),
                          contact.y() + up.y() * (vehicle_.groundOffset() + 0.005),
                          contact.z() + up.z() * vehicle_.groundOffset() + up.z() * 0.005 + lift);
      setBaseline(base);
      if (deepest() <= kMaxStartPenetration) return true;
    }
    return false;
  };
  const Eigen::Matrix3d level = base.linear();
  bool placed = lifted(Eigen::Vector3d(x, y, ground_z), level, false);
  if (!placed) {
    // Ground rising more than the lift under the footprint (a slope of a heap, a bump): the
    // pose of a plane fitted to the tops under the footprint, as a robot resting there takes.
    Eigen::AlignedBox3d extent;
    base.linear() = Eigen::Matrix3d::Identity();
    base.translation() = Eigen::Vector3d(x, y, ground_z + vehicle_.groundOffset());
    setBaseline(base);
    for (dGeomID g : vehicle_model_->geoms()) {
      dReal aabb[6];
      dGeomGetAABB(g, aabb);
      extent.extend(Eigen::Vector3d(aabb[0] - x, aabb[2] - y, 0.0));
      extent.extend(Eigen::Vector3d(aabb[1] - x, aabb[3] - y, 0.0));
    }
    const double reach = std::max(extent.max().x(), -extent.min().x());
    if (const auto plane =
            footprintPlane(*terrain_, x, y, ground_z, yaw, extent.min().x(), extent.max().x(),
                           extent.min().y(), extent.max().y(), reach)) {
      const Eigen::Vector3d normal = Eigen::Vector3d(-plane->y(), -plane->z(), 1.0).normalized();
      const Eigen::Matrix3d tilt =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), normal).toRotationMatrix();
      // The plane passes within the level pose's lift of the given contact, so a start under
      // the ground or inside a step stays invalid.
      placed = normal.z() > std::cos(kMaxStartTilt) &&
               std::abs(plane->x() - ground_z) <= kMaxStartLift &&
               lifted(Eigen::Vector3d(x, y, plane->x()), tilt * level, true);
    }
  }
  if (!placed) {
    std::ostringstream msg;
    msg << "start pose (" << x << ", " << y << ", " << ground_z
        << ") puts the robot inside the terrain";
    invalidStart(msg.str());
  }
  vehicle_model_->setTrackSpeeds(0.0, 0.0);
  vehicle_model_->setSetpoints(0.0, 0.0);
  if (robotInsideTerrain()) invalidStart("start pose puts the robot inside the terrain");
  const int steps = static_cast<int>(std::ceil(settings_.settle_time / settings_.step - 1e-9));
  for (int i = 0; i < steps; ++i)
    step();
  const Health h = health();
  if (!h.stable()) invalidStart("robot became unstable while settling at the start pose");
  if (chassisPose().translation().z() < base.translation().z() - 0.5) {
    invalidStart("no ground under the start pose");
  }
}

size_t Simulation::snapshotSize() const {
  return kHeader + kPerBody * vehicle_model_->bodies().size() +
         static_cast<size_t>(vehicle_model_->flipperCount()) + vehicle_model_->solverStateSize();
}

size_t Simulation::snapshotFlipperTargets() const {
  return kHeader + kPerBody * vehicle_model_->bodies().size();
}

std::vector<double> Simulation::snapshot() const {
  std::vector<double> out(snapshotSize());
  snapshot(out.data());
  return out;
}

void Simulation::snapshot(double* out) const {
  out[0] = time_;
  out[1] = vehicle_model_->trackSpeed(0);
  out[2] = vehicle_model_->trackSpeed(1);
  out[3] = vehicle_model_->setpoint(0);
  out[4] = vehicle_model_->setpoint(1);
  double* p = out + kHeader;
  for (dBodyID b : vehicle_model_->bodies()) {
    const dReal* pos = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    std::copy(pos, pos + 3, p);
    std::copy(q, q + 4, p + 3);
    std::copy(v, v + 3, p + 7);
    std::copy(w, w + 3, p + 10);
    p += kPerBody;
  }
  for (int f = 0; f < vehicle_model_->flipperCount(); ++f)
    *p++ = vehicle_model_->flipperTarget(f);
  vehicle_model_->saveSolverState(p);
}

void Simulation::restore(const double* state) {
  time_ = state[0];
  vehicle_model_->setTrackSpeeds(state[1], state[2]);
  vehicle_model_->setSetpoints(state[3], state[4]);
  const double* p = state + kHeader;
  for (dBodyID b : vehicle_model_->bodies()) {
    dBodySetPosition(b, p[0], p[1], p[2]);
    const dQuaternion q = {p[3], p[4], p[5], p[6]};
    dBodySetQuaternion(b, q);
    dBodySetLinearVel(b, p[7], p[8], p[9]);
    dBodySetAngularVel(b, p[10], p[11], p[12]);
    dBodySetForce(b, 0.0, 0.0, 0.0);
    dBodySetTorque(b, 0.0, 0.0, 0.0);
    p += kPerBody;
  }
  for (int f = 0; f < vehicle_model_->flipperCount(); ++f)
    vehicle_model_->setFlipperTarget(f, *p++);
  vehicle_model_->restoreSolverState(p);
}

int Simulation::flipperCount() const {
  return vehicle_model_->flipperCount();
}

void Simulation::setFlipperTargets(double front, double rear) {
  for (int f = 0; f < vehicle_model_->flipperCount(); ++f)
    vehicle_model_->setFlipperTarget(f, f < 2 ? front : rear);
}

void Simulation::setFlipperTarget(int flipper, double target) {
  if (flipper < 0 || flipper >= vehicle_model_->flipperCount()) {
    throw Error(Status::kInvalidInput,
                "flipper index " + std::to_string(flipper) + " out of range (" +
                    std::to_string(vehicle_model_->flipperCount()) + " flippers)");
  }
  vehicle_model_->setFlipperTarget(flipper, target);
}

std::vector<double> Simulation::flipperTargets() const {
  std::vector<double> out;
  for (int f = 0; f < vehicle_model_->flipperCount(); ++f)
    out.push_back(vehicle_model_->flipperTarget(f));
  return out;
}

std::vector<double> Simulation::flipperAngles() const {
  std::vector<double> out;
  for (int f = 0; f < vehicle_model_->flipperCount(); ++f)
    out.push_back(vehicle_model_->flipperAngle(f));
  return out;
}

void Simulation::setTrackSpeeds(double left, double right) {
  const double limit = vehicle_.track.max_speed;
  auto clamp = [limit](double v) { return std::isfinite(v) ? std::clamp(v, -limit, limit) : 0.0; };
  vehicle_model_->setTrackSpeeds(clamp(left), clamp(right));
}

Eigen::Vector2d Simulation::trackSpeeds() const {
  return Eigen::Vector2d(vehicle_model_->trackSpeed(0), vehicle_model_->trackSpeed(1));
}

Eigen::Vector2d Simulation::achievedTrackSpeeds() const {
  return Eigen::Vector2d(vehicle_model_->achievedTrackSpeed(0),
                         vehicle_model_->achievedTrackSpeed(1));
}

namespace {

// dBodySetQuaternion normalises q and recomputes R from it, while the integrator leaves its own
// R and a q that normalising again changes in the last bits (for 13 % of quaternions no
// number of normalisations reaches a fixed point). After each step every body is set to the
// nearest quaternion, within four ulps per component, that normalisation leaves unchanged:
// the live state is then exactly what restore() rebuilds from a snapshot, so motions planned
// with a restore every propagation step and a continuous re-simulation agree bitwise.
// dBodySetQuaternion normalises with the same routine as dNormalize4 (dxSafeNormalize4), so the
// test runs on a copy: no rotation matrix and no geom update per candidate (the search was 9 %
// of a chain step). Only called on finite, non-zero quaternions (dNormalize4 reports failure).
bool isFixed(const dQuaternion q) {
  dQuaternion c = {q[0], q[1], q[2], q[3]};
  dNormalize4(c);
  return c[0] == q[0] && c[1] == q[1] && c[2] == q[2] && c[3] == q[3];
}

void canonicaliseOrientation(dBodyID body) {
  const dReal* current = dBodyGetQuaternion(body);
  const dQuaternion q = {current[0], current[1], current[2], current[3]};
  const double norm2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (!std::isfinite(norm2) || norm2 < 0.25) return;  // broken body: health() reports it
  // Growing boxes of ulps, each in code order (a box's inner points failed in the box before;
  // the first box's centre is q itself), with each component moved -4..4 ulps computed once.
  constexpr int kMaxUlps = 4;
  double shifted[4][2 * kMaxUlps + 1];
  for (int i = 0; i < 4; ++i) {
    shifted[i][kMaxUlps] = q[i];
    for (int u = 1; u <= kMaxUlps; ++u) {
      shifted[i][kMaxUlps + u] = std::nextafter(shifted[i][kMaxUlps + u - 1], 2.0);
      shifted[i][kMaxUlps - u] = std::nextafter(shifted[i][kMaxUlps - u + 1], -2.0);
    }
  }
  for (int radius = 1; radius <= kMaxUlps; ++radius) {
    const int width = 2 * radius + 1;
    const int count = width * width * width * width;
    for (int code = 0; code < count; ++code) {
      dQuaternion c;
      bool inner = radius > 1;
      for (int i = 0, rest = code; i < 4; ++i, rest /= width) {
        const int ulps = rest % width - radius;
        inner = inner && std::abs(ulps) < radius;
        c[i] = shifted[i][kMaxUlps + ulps];
      }
      if (!inner && isFixed(c)) {
        dBodySetQuaternion(body, c);
        return;
      }
    }
  }
  dBodySetQuaternion(body, q);  // no fixed point nearby (rare): the closest we have
}

}  // namespace

void Simulation::step() {
  // One substep is exactly the former single step (same seed, same order).
  const unsigned long index = static_cast<unsigned long>(std::llround(time_ / settings_.step));
  bool chassis = false, wheel = false;
  for (int k = 0; k < substeps_; ++k) {
    vehicle_model_->prepareStep();
    chassis = chassis || vehicle_model_->chassisContact();
    wheel = wheel || vehicle_model_->wheelContact();
    world_->step(index * static_cast<unsigned long>(substeps_) + static_cast<unsigned long>(k));
    vehicle_model_->finishStep();
  }
  vehicle_model_->endStep();
  // Only the state between steps is snapshot state: canonical orientations there suffice for
  // bitwise restores (once per step, not per substep: the search was 10 % of a chain step).
  for (dBodyID body : vehicle_model_->bodies())
    canonicaliseOrientation(body);
  step_chassis_contact_ = chassis;
  step_wheel_contact_ = wheel;
  time_ += settings_.step;
}

void Simulation::run(double seconds) {
  const int steps = static_cast<int>(std::llround(seconds / settings_.step));
  for (int i = 0; i < steps; ++i)
    step();
}

double Simulation::stepTime() const {
  return settings_.step;
}

int Simulation::lastStepContacts() const {
  return world_->lastStepContacts();
}

void Simulation::setRecordContactForces(bool on) {
  world_->setRecordContactForces(on);
}

const std::vector<ContactForce>& Simulation::contactForces() const {
  return world_->contactForces();
}

void Simulation::clearContactForces() {
  world_->clearContactForces();
}

Eigen::Isometry3d Simulation::chassisPose() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const dReal* q = dBodyGetQuaternion(vehicle_model_->chassis());
  pose.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  pose.translation() = bodyPosition(vehicle_model_->chassis());
  return pose;
}

Eigen::Vector3d Simulation::chassisLinearVelocity() const {
  const dReal* v = dBodyGetLinearVel(vehicle_model_->chassis());
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d Simulation::chassisAngularVelocity() const {
  const dReal* w = dBodyGetAngularVel(vehicle_model_->chassis());
  return Eigen::Vector3d(w[0], w[1], w[2]);
}

Health Simulation::health(const HealthLimits& limits) const {
  Health h;
  h.chassis_contact = step_chassis_contact_;  // in any substep of the last step
  h.wheel_contact = step_wheel_contact_;
  const Eigen::Matrix3d r = chassisPose().linear();
  // Roll/pitch of the chassis z axis (yaw-independent).
  h.roll = std::atan2(r(2, 1), r(2, 2));
  h.pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  for (dBodyID b : vehicle_model_->bodies()) {
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(p[i]) || !std::isfinite(v[i]) || !std::isfinite(w[i])) h.non_finite = true;
    }
    for (int i = 0; i < 4; ++i) {
      if (!std::isfinite(q[i])) h.non_finite = true;
    }
    h.max_linear_speed =
        std::max(h.max_linear_speed, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    if (!vehicle_model_->isWheel(b)) {
      h.max_angular_speed =
          std::max(h.max_angular_speed, std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
    }
  }
  if (h.non_finite || h.max_linear_speed > limits.max_linear_speed ||
      h.max_angular_speed > limits.max_angular_speed) {
    h.exploding = !h.non_finite;
  }
  vehicle_model_->planarErrors(&h.max_planar_error, &h.max_planar_angle);
  h.max_hinge_error = vehicle_model_->maxHingeError();
  const double torque_limit = vehicle_.flipper.max_torque;
  for (int f = 0; f < vehicle_model_->flipperCount(); ++f) {
    const FlipperParams& fp = vehicle_model_->flipperParams(f);
    const double angle = vehicle_model_->flipperAngle(f);
    const bool at_limit =
        angle <= fp.lower + kFlipperLimitMargin || angle >= fp.upper - kFlipperLimitMargin;
    h.flipper_at_limit = h.flipper_at_limit || at_limit;
    // At a stop the stop carries the load; elsewhere a torque at the limit is the servo's.
    if (!at_limit && std::abs(vehicle_model_->flipperTorque(f)) >= 0.98 * torque_limit)
      h.flipper_saturated = true;
  }
  return h;
}

bool Simulation::robotInsideTerrain() const {
  for (dBodyID b : vehicle_model_->bodies()) {
    const bool major = b == vehicle_model_->chassis() || vehicle_model_->isWheel(b);
    if (major && terrain_->occupied(bodyPosition(b))) return true;
  }
  return false;
}

int Simulation::linksInsideTerrain() const {
  int count = 0;
  for (dBodyID b : vehicle_model_->bodies()) {
    const bool major = b == vehicle_model_->chassis() || vehicle_model_->isWheel(b);
    if (!major && terrain_->occupied(bodyPosition(b))) ++count;
  }
  return count;
}

}  // namespace tracked_planner::physics
