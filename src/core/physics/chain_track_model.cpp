#include "tracked_planner/physics/chain_track_model.h"

#include <algorithm>
#include <cmath>

namespace tracked_planner::physics {
namespace {

bool aabbOverlap(dGeomID a, dGeomID b) {
  dReal x[6], y[6];
  dGeomGetAABB(a, x);
  dGeomGetAABB(b, y);
  return x[0] <= y[1] && y[0] <= x[1] && x[2] <= y[3] && y[2] <= x[3] && x[4] <= y[5] &&
         y[4] <= x[5];
}

}  // namespace

ChainTrackModel::ChainTrackModel(OdeWorld& world, OctreeTerrain& terrain,
                                 const VehicleParams& params)
    : VehicleModel(world, terrain, params) {
  const VehicleParams& p = params_;
  const TrackParams& t = p.track;
  buildChassisAndFrames(t.track_body_mass, true);

  std::vector<Eigen::Vector2d> centres;
  for (const WheelParams& w : p.wheels)
    centres.emplace_back(w.x, w.z);
  const TrackPath path(centres, p.pitchRadius());
  const std::vector<Eigen::Vector2d> hinges = path.chainHinges(t.element_count, &pitch_);
  const double element_length = t.element_length > 0.0 ? t.element_length : 0.95 * pitch_;
  // The wheels touch the middle of each chord wrapped around them, minus a little clearance.
  const double half_angle = std::asin(std::min(1.0, 0.5 * pitch_ / p.pitchRadius()));
  const double wheel_contact_radius =
      p.pitchRadius() * std::cos(half_angle) - 0.5 * t.element_thickness - 5e-4;
  // Bottom runs are driven at the contact radius, wrapped elements at the pitch radius; the
  // chain runs between the two (measured on flat ground), so convert with their mean.
  drive_radius_ = 0.5 * (wheel_contact_radius + p.pitchRadius());

  for (int side = 0; side < 2; ++side) {
    const double y = sideSign(side) * p.track_y;
    // Wheels: ODE cylinders lie along their body z, so turn body z onto the lateral axis.
    const Eigen::Matrix3d wheel_rot =
        Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
    for (const WheelParams& w : p.wheels) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = wheel_rot;
      pose.translation() = Eigen::Vector3d(w.x, y, w.z);
      dMass m;
      dMassSetCylinderTotal(&m, w.mass, 3, w.radius, t.width);
      Wheel wheel;
      wheel.role = w.role;
      wheel.body = addBody(pose, m);
      wheel.geom = addCylinder(wheel.body, wheel_contact_radius, t.width);
      if (w.role == WheelRole::kIdler) {
        // Tensioner: a hinge2 whose suspension (along axis 1, the idler's travel away from the
        // other axles) is a spring-damper; its rest point lies tension/stiffness further out,
        // so the chain built around the nominal idler position starts pretensioned.
        Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
        for (const Eigen::Vector2d& c : centres)
          centroid += c / static_cast<double>(centres.size());
        const Eigen::Vector2d dir = (Eigen::Vector2d(w.x, w.z) - centroid).normalized();
        const double preload = t.tension / t.tensioner_stiffness;
        const Eigen::Vector3d out(w.x + preload * dir.x(), y, w.z + preload * dir.y());
        dBodySetPosition(wheel.body, out.x(), out.y(), out.z());
        wheel.hinge = dJointCreateHinge2(world_.world(), nullptr);
        dJointAttach(wheel.hinge, frame_[side], wheel.body);
        dJointSetHinge2Anchor(wheel.hinge, out.x(), out.y(), out.z());
        const dReal axis1[3] = {dir.x(), 0.0, dir.y()};
        const dReal axis2[3] = {0.0, 1.0, 0.0};
        dJointSetHinge2Axes(wheel.hinge, axis1, axis2);
        dJointSetHinge2Param(wheel.hinge, dParamLoStop, 0.0);
        dJointSetHinge2Param(wheel.hinge, dParamHiStop, 0.0);
        const double h = world_.settings().step;
        const double hk = h * t.tensioner_stiffness;
        dJointSetHinge2Param(wheel.hinge, dParamSuspensionERP, hk / (hk + t.tensioner_damping));
        dJointSetHinge2Param(wheel.hinge, dParamSuspensionCFM, 1.0 / (hk + t.tensioner_damping));
        dBodySetPosition(wheel.body, w.x, y, w.z);
        tensioners_.push_back(wheel.hinge);
      } else {
        wheel.hinge = dJointCreateHinge(world_.world(), nullptr);
        dJointAttach(wheel.hinge, wheel.body, frame_[side]);
        dJointSetHingeAnchor(wheel.hinge, w.x, y, w.z);
        dJointSetHingeAxis(wheel.hinge, 0.0, 1.0, 0.0);
        if (w.role == WheelRole::kSprocket) {
          sprocket_[side] = wheel.hinge;
          dJointSetHingeParam(wheel.hinge, dParamFMax, t.max_torque);
          dJointSetHingeParam(wheel.hinge, dParamVel, 0.0);
        }
      }
      wheels_[side].push_back(wheel);
    }
    // Elements: origin on the pitch line mid-chord, x along the chain (counter-clockwise seen
    // from +y), z outward (grouser side), y = -world y for every element.
    const int n = t.element_count;
    dMass em;
    dMassSetBoxTotal(&em, t.element_mass, element_length, t.width,
                     t.element_thickness + t.grouser_height);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = hinges[i];
      const Eigen::Vector2d& b = hinges[(i + 1) % n];
      const Eigen::Vector2d d = (b - a).normalized();
      Eigen::Matrix3d r;
      r.col(0) = Eigen::Vector3d(d.x(), 0.0, d.y());
      r.col(2) = Eigen::Vector3d(d.y(), 0.0, -d.x());
      r.col(1) = r.col(2).cross(r.col(0));
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = r;
      const Eigen::Vector2d mid = 0.5 * (a + b);
      pose.translation() = Eigen::Vector3d(mid.x(), y, mid.y());
      Element e;
      e.body = addBody(pose, em);
      e.plate = addBox(e.body, Eigen::Vector3d(element_length, t.width, t.element_thickness),
                       Eigen::Vector3d::Zero());
      e.grouser =
          t.grouser_height > 0.0
              ? addBox(e.body, Eigen::Vector3d(t.grouser_thickness, t.width, t.grouser_height),
                       Eigen::Vector3d(0.0, 0.0, 0.5 * (t.element_thickness + t.grouser_height)))
              : nullptr;
      chain_[side].push_back(e);
      elements_[side].push_back(e.body);
    }
  }
  // Joints of the two tracks are created interleaved link by link, like the per-step rows in
  // prepareStep(): QuickStep sweeps joints in list order, and all of one track first biases
  // the solution towards it (a straight run then curves).
  const int n = t.element_count;
  planar_.resize(2 * n);
  for (int i = 0; i < n; ++i) {
    for (int side = 0; side < 2; ++side) {
      const double y = sideSign(side) * p.track_y;
      planar_[side * n + i] = std::make_unique<PlanarJoint>(
          world_.world(), chain_[side][i].body, frame_[side], Eigen::Vector3d(0.0, -1.0, 0.0),
          Eigen::Vector3d(0.0, y, 0.0), Eigen::Vector3d(0.0, 1.0, 0.0));
      const Eigen::Vector2d& h = hinges[(i + 1) % n];
      dJointID hinge = dJointCreateHinge(world_.world(), nullptr);
      dJointAttach(hinge, chain_[side][i].body, chain_[side][(i + 1) % n].body);
      dJointSetHingeAnchor(hinge, h.x(), y, h.y());
      dJointSetHingeAxis(hinge, 0.0, 1.0, 0.0);
      // Links bend freely around the wheels but resist backbend, as real track links do: an
      // unsupported run otherwise folds around a step edge like a rope. ODE measures the angle
      // from the built pose, positive when the chain wraps further (convex).
      const Eigen::Vector2d d0 = (hinges[(i + 1) % n] - hinges[i]).normalized();
      const Eigen::Vector2d d1 = (hinges[(i + 2) % n] - hinges[(i + 1) % n]).normalized();
      const double bend0 = std::atan2(d0.x() * d1.y() - d0.y() * d1.x(), d0.dot(d1));
      dJointSetHingeParam(hinge, dParamLoStop, -t.max_backbend - bend0);
      dJointSetHingeParam(hinge, dParamHiStop, 0.5 * M_PI - bend0);
      hinges_.push_back(hinge);
    }
  }
}

void ChainTrackModel::prepareStep() {
  const WorldSettings& ws = world_.settings();
  const double fps = 1.0 / ws.step;
  rampSetpoints();
  for (int side = 0; side < 2; ++side) {
    // Forward track speed turns the sprocket about +y (the bottom run moves backwards).
    dJointSetHingeParam(sprocket_[side], dParamVel, setpoint_[side] / drive_radius_);
  }
  // Rows of the left and right tracks are interleaved link by link: QuickStep sweeps rows in
  // creation order, and one track entirely first biases the solution towards it (the robot
  // then drifts to one side).
  const int n_links = static_cast<int>(chain_[0].size());
  for (int i = 0; i < n_links; ++i) {
    for (int side = 0; side < 2; ++side)
      planar_[side * n_links + i]->addRows(world_.stepGroup(), fps, ws.erp);
  }

  const int chassis_hits = terrainContacts(chassis_geom_);
  chassis_contact_ = chassis_hits > 0;
  addTerrainContacts(chassis_hits, chassis_, ws.chassis_terrain, nullptr);
  wheel_contact_ = false;
  for (size_t k = 0; k < wheels_[0].size(); ++k) {
    for (int side = 0; side < 2; ++side) {
      const Wheel& w = wheels_[side][k];
      const int n = terrainContacts(w.geom);
      if (n > 0) {
        wheel_contact_ = true;
        addTerrainContacts(n, w.body, ws.default_material, nullptr);
      }
    }
  }
  for (int i = 0; i < n_links; ++i) {
    for (int side = 0; side < 2; ++side) {
      const Element& e = chain_[side][i];
      const Eigen::Vector3d along = bodyRotation(e.body).col(0);
      for (dGeomID g : {e.grouser, e.plate}) {
        if (!g) continue;
        // Grousers are smaller than a voxel: they must not hook the voxel staircase of a slope.
        terrain_.setNormalMode(g == e.grouser ? OctreeTerrain::NormalMode::kSurface
                                              : OctreeTerrain::NormalMode::kKeepRobotFaces);
        const int n = terrainContacts(g);
        if (n > 0) addTerrainContacts(n, e.body, ws.track_terrain, &along);
      }
      terrain_.setNormalMode(OctreeTerrain::NormalMode::kKeepRobotFaces);
      for (const Wheel& w : wheels_[side]) {
        if (!aabbOverlap(w.geom, e.plate)) continue;
        const int n = dCollide(w.geom, e.plate, 4, contact_buffer_.data(), sizeof(dContactGeom));
        // The sprocket's teeth engage the links (high friction proportional to the contact
        // force, so a link lifting off is released); idlers and road wheels roll on them.
        const ContactMaterial& m =
            w.role == WheelRole::kSprocket ? ws.sprocket_link : ws.wheel_track;
        for (int c = 0; c < n; ++c)
          world_.addContact(contact_buffer_[c], w.body, e.body, m);
      }
    }
  }
}

double ChainTrackModel::achievedTrackSpeed(int side) const {
  return dJointGetHingeAngleRate(sprocket_[side]) * drive_radius_;
}

void ChainTrackModel::planarErrors(double* offset, double* angle) const {
  *offset = 0.0;
  *angle = 0.0;
  for (const auto& joint : planar_) {
    *offset = std::max(*offset, std::abs(joint->offset()));
    *angle = std::max(*angle, std::abs(joint->angularError()));
  }
}

double ChainTrackModel::maxHingeError() const {
  double worst = 0.0;
  for (dJointID h : hinges_) {
    dVector3 a1, a2;
    dJointGetHingeAnchor(h, a1);
    dJointGetHingeAnchor2(h, a2);
    worst = std::max(
        worst, std::sqrt((a1[0] - a2[0]) * (a1[0] - a2[0]) + (a1[1] - a2[1]) * (a1[1] - a2[1]) +
                         (a1[2] - a2[2]) * (a1[2] - a2[2])));
  }
  return worst;
}

bool ChainTrackModel::isWheel(dBodyID body) const {
  for (int side = 0; side < 2; ++side) {
    for (const Wheel& w : wheels_[side]) {
      if (w.body == body) return true;
    }
  }
  return false;
}

}  // namespace tracked_planner::physics
