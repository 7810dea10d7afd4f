#include "tracked_planner/physics/chain_track_model.h"

#include <Eigen/Cholesky>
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

// Distance between a hinge's two anchors (0 when the joint holds).
double hingeGap(dJointID hinge) {
  dVector3 a1, a2;
  dJointGetHingeAnchor(hinge, a1);
  dJointGetHingeAnchor2(hinge, a2);
  return std::sqrt((a1[0] - a2[0]) * (a1[0] - a2[0]) + (a1[1] - a2[1]) * (a1[1] - a2[1]) +
                   (a1[2] - a2[2]) * (a1[2] - a2[2]));
}

// The chain model splits a flipper's mass between its frame and its two wheels.
constexpr double kFlipperFrameShare = 0.7;
constexpr double kFlipperBaseWheelShare = 0.2;
constexpr double kFlipperTipWheelShare = 0.1;

}  // namespace

ChainTrackModel::ChainTrackModel(OdeWorld& world, OctreeTerrain& terrain,
                                 const VehicleParams& params)
    : VehicleModel(world, terrain, params) {
  const VehicleParams& p = params_;
  const TrackParams& t = p.track;
  buildChassisAndFrames(t.track_body_mass, true);
  // Loops hold joint feedback structs that ODE points into: the vector never reallocates.
  pairs_.reserve(1 + p.flippers.size());
  LoopSpec main[2];
  for (int side = 0; side < 2; ++side) {
    LoopSpec& s = main[side];
    s.carrier = frame_[side];
    s.carrier_rest = Eigen::Vector3d::Zero();
    s.y = sideSign(side) * p.track_y;
    for (const WheelParams& w : p.wheels)
      s.wheels.push_back({w.role, w.x, w.z, w.radius, w.mass});
    s.element_count = t.element_count;
    s.element_mass = t.element_mass;
    s.width = t.width;
    s.tension = t.tension;
    s.tensioner_stiffness = t.tensioner_stiffness;
    s.drive_torque = t.max_torque;
  }
  buildPair(main);

  buildFlippers([](const FlipperParams& f) { return kFlipperFrameShare * f.mass; });
  for (int end = 0; end * 2 < flipperCount(); ++end) {
    LoopSpec spec[2];
    for (int side = 0; side < 2; ++side) {
      const int index = end * 2 + side;
      spec[side].flipper = index;
      const FlipperParams& f = flipperParams(index);
      LoopSpec& s = spec[side];
      s.carrier = flipperBody(index);
      s.carrier_rest = flipperRest(index).translation();
      s.y = s.carrier_rest.y();
      s.wheels = {
          {WheelRole::kSprocket, f.pivot_x, f.pivot_z, f.base_radius,
           kFlipperBaseWheelShare * f.mass},
          {WheelRole::kIdler, f.tip_x, f.tip_z, f.tip_radius, kFlipperTipWheelShare * f.mass}};
      s.element_count = p.flipper.element_count;
      s.element_mass = p.flipper.element_mass;
      s.width = f.width;
      s.tension = p.flipper.tension;
      s.tensioner_stiffness = p.flipper.tensioner_stiffness < 0.0 ? t.tensioner_stiffness
                                                                  : p.flipper.tensioner_stiffness;
      s.drive_torque = t.max_torque;
    }
    buildPair(spec);
  }
  for (LoopPair& pair : pairs_) {
    for (Loop& loop : pair.loop) {
      if (loop.tensioner) dJointSetFeedback(loop.tensioner, &loop.tensioner_feedback);
    }
  }
  if (world_.settings().chain_solver == "loop_blocks") {
    std::vector<WorldStepper::LoopSpec> loops;
    for (const LoopPair& pair : pairs_) {
      for (const Loop& loop : pair.loop)
        loops.push_back({loop.carrier, loop.hinges});
    }
    world_.setStepper(std::make_unique<WorldStepper>(world_.world(), bodies(), std::move(loops),
                                                     world_.settings().iterations));
  }
  if (world_.settings().chain_warm_start) {
    // Link hinges and the wheel axles (not the tensioner: its spring row is soft, and a warm
    // start would stiffen it).
    std::vector<std::pair<dJointID, bool>> joints;
    for (const LoopPair& pair : pairs_) {
      for (const Loop& loop : pair.loop) {
        for (dJointID h : loop.hinges)
          joints.emplace_back(h, true);
        for (const Wheel& w : loop.wheels) {
          if (w.role != WheelRole::kIdler) joints.emplace_back(w.hinge, false);
        }
      }
    }
    warm_.resize(joints.size());
    for (size_t i = 0; i < joints.size(); ++i) {
      WarmJoint& w = warm_[i];
      w.joint = joints[i].first;
      w.in_plane = joints[i].second;
      w.body1 = dJointGetBody(w.joint, 0);
      w.body2 = dJointGetBody(w.joint, 1);
      dJointSetFeedback(w.joint, &w.feedback);
    }
  }
}

void ChainTrackModel::applyWarmStart() {
  for (WarmJoint& w : warm_) {
    dVector3 a1, a2, axis;
    dJointGetHingeAnchor(w.joint, a1);
    dJointGetHingeAnchor2(w.joint, a2);
    dJointGetHingeAxis(w.joint, axis);
    const dReal* p1 = dBodyGetPosition(w.body1);
    double along = 0.0;
    for (int i = 0; i < 3; ++i) {
      w.arm[i] = a1[i] - p1[i];
      w.axis[i] = axis[i];
      along += w.torque[i] * axis[i];
    }
    dReal t[3];
    for (int i = 0; i < 3; ++i)
      t[i] = w.torque[i] - along * axis[i];
    dBodyAddForceAtPos(w.body1, w.force[0], w.force[1], w.force[2], a1[0], a1[1], a1[2]);
    dBodyAddForceAtPos(w.body2, -w.force[0], -w.force[1], -w.force[2], a2[0], a2[1], a2[2]);
    dBodyAddTorque(w.body1, t[0], t[1], t[2]);
    dBodyAddTorque(w.body2, -t[0], -t[1], -t[2]);
  }
}

void ChainTrackModel::applyPretension() {
  for (const LoopPair& pair : pairs_) {
    for (const Loop& loop : pair.loop) {
      if (loop.tension <= 0.0) continue;
      const Eigen::Vector3d f = loop.tension * (bodyRotation(loop.carrier) * loop.tensioner_axis);
      // At the idler's axle on both bodies: the pair is a pure internal force.
      const dReal* at = dBodyGetPosition(loop.idler);
      dBodyAddForce(loop.idler, f.x(), f.y(), f.z());
      dBodyAddForceAtPos(loop.carrier, -f.x(), -f.y(), -f.z(), at[0], at[1], at[2]);
    }
  }
}

void ChainTrackModel::addInnerStops() {
  for (const LoopPair& pair : pairs_) {
    for (const Loop& loop : pair.loop) {
      if (!loop.tensioner || dJointGetType(loop.tensioner) != dJointTypeHinge2) continue;
      const double past_stop = -(travelOf(loop) + kInnerStopClearance);  // m inside the stop
      if (past_stop <= 0.0) continue;
      const Eigen::Vector3d n = bodyRotation(loop.carrier) * loop.tensioner_axis;
      const dReal* at = dBodyGetPosition(loop.idler);
      // Normal along the travel into the idler (body 1): the row only pushes it out, and
      // corrects the depth with the world's ERP like any contact.
      dContact contact{};
      contact.surface.mode = 0;
      contact.surface.mu = 0.0;
      for (int i = 0; i < 3; ++i) {
        contact.geom.pos[i] = at[i];
        contact.geom.normal[i] = n[i];
      }
      contact.geom.depth = past_stop;
      world_.addContactJoint(contact, loop.idler, loop.carrier);
    }
  }
}

void ChainTrackModel::finishStep() {
  if (world_.settings().chain_projection > 0 && world_.settings().chain_projection_every_substep)
    projectLoops();
  for (WarmJoint& w : warm_) {
    const dJointFeedback& f = w.feedback;
    // The solve's torque on body 1 less the moment of its force about body 1's origin.
    const double* r = w.arm;
    double t[3] = {f.t1[0] - (r[1] * f.f1[2] - r[2] * f.f1[1]),
                   f.t1[1] - (r[2] * f.f1[0] - r[0] * f.f1[2]),
                   f.t1[2] - (r[0] * f.f1[1] - r[1] * f.f1[0])};
    const double along = t[0] * w.axis[0] + t[1] * w.axis[1] + t[2] * w.axis[2];
    if (w.in_plane) {
      const double normal = f.f1[0] * w.axis[0] + f.f1[1] * w.axis[1] + f.f1[2] * w.axis[2];
      for (int i = 0; i < 3; ++i)
        w.force[i] += f.f1[i] - normal * w.axis[i];
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      w.force[i] += f.f1[i];
      w.torque[i] += t[i] - along * w.axis[i];
    }
  }
}

void ChainTrackModel::endStep() {
  if (world_.settings().chain_projection > 0 && !world_.settings().chain_projection_every_substep)
    projectLoops();
  last_raw_hinge_ = raw_hinge_;
  last_raw_planar_ = raw_planar_;
  raw_hinge_ = 0.0;
  raw_planar_ = 0.0;
}

void ChainTrackModel::projectLoops() {
  const int mode = world_.settings().chain_projection;
  for (const LoopPair& pair : pairs_) {
    for (const Loop& loop : pair.loop)
      projectLoop(loop, mode != 3, mode >= 2);
  }
}

void ChainTrackModel::projectLoop(const Loop& loop, bool positions, bool velocities) {
  // Work in the carrier's frame, the carrier held (it outweighs a link 30-700 times): a link
  // is (x, z, theta) there once it lies on its plane with its hinge axis along the normal.
  const Eigen::Matrix3d rc = bodyRotation(loop.carrier);
  const Eigen::Vector3d pc = bodyPosition(loop.carrier);
  const size_t n = loop.links.size();
  projected_.resize(n);
  double planar = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const dBodyID body = loop.links[i];
    const Eigen::Vector3d p = rc.transpose() * (bodyPosition(body) - pc);
    const Eigen::Matrix3d r = rc.transpose() * bodyRotation(body);
    planar = std::max(planar, std::abs(p.y() - loop.plane_y));
    LoopProjection::Link& l = projected_[i];
    l.x = p.x();
    l.z = p.z();
    l.theta = std::atan2(r(2, 0), r(0, 0));
    l.inv_mass = loop.link_inv_mass;
    l.inv_inertia = loop.link_inv_inertia;
  }
  raw_planar_ = std::max(raw_planar_, planar);
  const double half_pitch = 0.5 * loop.pitch;
  // Links that the ground holds keep their friction when they are left where the solve put
  // them: positions are projected only where the loop has opened past the threshold.
  const double threshold = world_.settings().chain_projection_threshold;
  const double raw_gap = LoopProjection::maxGap(projected_, half_pitch);  // as the solve left it
  raw_hinge_ = std::max(raw_hinge_, raw_gap);
  // The hinges' own anchor distance too: two neighbours off their plane in opposite senses
  // open a hinge across it that neither the in-plane gap nor one link's offset shows.
  if (positions && threshold > 0.0 && planar <= threshold && raw_gap <= threshold &&
      std::all_of(loop.hinges.begin(), loop.hinges.end(),
                  [threshold](dJointID h) { return hingeGap(h) <= threshold; }))
    positions = false;
  // Newton on the exact constraints: a step's gaps (< 1 cm) close to 1e-7 m in 2-3 iterations.
  if (positions) projection_.projectPositions(&projected_, half_pitch, 4, 1e-7);
  const Eigen::Vector3d vc(dBodyGetLinearVel(loop.carrier));
  const Eigen::Vector3d wc(dBodyGetAngularVel(loop.carrier));
  if (velocities) {
    // Velocities relative to the carrier's frame, in its coordinates; theta turns about -y.
    const double max_rate = world_.settings().chain_link_max_rate;
    projected_rates_.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const dBodyID body = loop.links[i];
      const LoopProjection::Link& l = projected_[i];
      const Eigen::Vector3d at = pc + rc * Eigen::Vector3d(l.x, loop.plane_y, l.z);
      const Eigen::Vector3d v =
          rc.transpose() * (Eigen::Vector3d(dBodyGetLinearVel(body)) - vc - wc.cross(at - pc));
      const Eigen::Vector3d w = rc.transpose() * (Eigen::Vector3d(dBodyGetAngularVel(body)) - wc);
      projected_rates_[i] = Eigen::Vector3d(v.x(), v.z(), -w.y());
      if (max_rate > 0.0)
        projected_rates_[i].z() = std::clamp(projected_rates_[i].z(), -max_rate, max_rate);
    }
    projection_.projectVelocities(projected_, half_pitch, &projected_rates_);
  }
  // The velocity projection is an impulse between each link and the carrier: the carrier takes
  // the opposite of the momentum the links gain, so a free-falling robot keeps its momentum.
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    const dBodyID body = loop.links[i];
    const LoopProjection::Link& l = projected_[i];
    const double c = std::cos(l.theta), s = std::sin(l.theta);
    Eigen::Matrix3d local;
    local << c, 0.0, s, 0.0, -1.0, 0.0, s, 0.0, -c;
    const Eigen::Matrix3d r = rc * local;
    const Eigen::Vector3d p =
        positions ? Eigen::Vector3d(pc + rc * Eigen::Vector3d(l.x, loop.plane_y, l.z))
                  : bodyPosition(body);
    if (positions) {
      dBodySetPosition(body, p.x(), p.y(), p.z());
      const dMatrix3 m = {r(0, 0), r(0, 1), r(0, 2), 0.0,     r(1, 0), r(1, 1),
                          r(1, 2), 0.0,     r(2, 0), r(2, 1), r(2, 2), 0.0};
      dBodySetRotation(body, m);
    }
    if (velocities) {
      const Eigen::Vector3d& q = projected_rates_[i];
      const Eigen::Vector3d v = vc + wc.cross(p - pc) + rc * Eigen::Vector3d(q.x(), 0.0, q.y());
      const Eigen::Vector3d w = wc + rc * Eigen::Vector3d(0.0, -q.z(), 0.0);
      dMass m;
      dBodyGetMass(body, &m);
      const Eigen::Matrix3d inertia_local =
          Eigen::Map<const Eigen::Matrix<dReal, 3, 4, Eigen::RowMajor>>(m.I).leftCols<3>();
      const Eigen::Vector3d dp = m.mass * (v - Eigen::Vector3d(dBodyGetLinearVel(body)));
      const Eigen::Vector3d dw = w - Eigen::Vector3d(dBodyGetAngularVel(body));
      impulse += dp;
      moment += (p - pc).cross(dp) + r * inertia_local * r.transpose() * dw;
      dBodySetLinearVel(body, v.x(), v.y(), v.z());
      dBodySetAngularVel(body, w.x(), w.y(), w.z());
    }
  }
  if (velocities) {
    dMass m;
    dBodyGetMass(loop.carrier, &m);
    const Eigen::Matrix3d inertia_local =
        Eigen::Map<const Eigen::Matrix<dReal, 3, 4, Eigen::RowMajor>>(m.I).leftCols<3>();
    const Eigen::Vector3d v = vc - impulse / m.mass;
    const Eigen::Vector3d w = wc - (rc * inertia_local * rc.transpose()).ldlt().solve(moment);
    dBodySetLinearVel(loop.carrier, v.x(), v.y(), v.z());
    dBodySetAngularVel(loop.carrier, w.x(), w.y(), w.z());
  }
}

size_t ChainTrackModel::solverStateSize() const {
  return warm_.size() * kWarmDoubles + (world_.stepper() ? world_.stepper()->warmStartSize() : 0);
}

void ChainTrackModel::saveSolverState(double* out) const {
  for (const WarmJoint& w : warm_) {
    out = std::copy(w.force, w.force + 3, out);
    out = std::copy(w.torque, w.torque + 3, out);
  }
  if (world_.stepper()) world_.stepper()->saveWarmStart(out);
}

void ChainTrackModel::restoreSolverState(const double* in) {
  for (WarmJoint& w : warm_) {
    std::copy(in, in + 3, w.force);
    std::copy(in + 3, in + 6, w.torque);
    in += kWarmDoubles;
  }
  if (world_.stepper()) world_.stepper()->restoreWarmStart(in);
}

void ChainTrackModel::clearSolverState() {
  if (world_.stepper()) world_.stepper()->clearWarmStart();
  for (WarmJoint& w : warm_) {
    std::fill(w.force, w.force + 3, 0.0);
    std::fill(w.torque, w.torque + 3, 0.0);
  }
}

std::vector<Eigen::Vector2d> ChainTrackModel::buildLoopBodies(const LoopSpec& spec, Loop* loop) {
  const TrackParams& t = params_.track;
  std::vector<Eigen::Vector2d> centres;
  std::vector<double> radii;
  for (const WheelSpec& w : spec.wheels) {
    centres.emplace_back(w.x, w.z);
    radii.push_back(w.radius + 0.5 * t.element_thickness);  // the chain's pitch line
  }
  const TrackPath path(centres, radii);
  const std::vector<Eigen::Vector2d> hinges = path.chainHinges(spec.element_count, &loop->pitch);
  const double pitch = loop->pitch;
  const double element_length = t.element_length > 0.0 ? t.element_length : 0.95 * pitch;
  loop->carrier = spec.carrier;
  building_flipper_ = spec.flipper;
  const double y = spec.y;
  // Wheels: ODE cylinders lie along their body z, so turn body z onto the lateral axis.
  const Eigen::Matrix3d wheel_rot =
      Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (const WheelSpec& w : spec.wheels) {
    // The wheel touches the middle of each chord wrapped around it, minus a little clearance.
    const double pitch_radius = w.radius + 0.5 * t.element_thickness;
    const double half_angle = std::asin(std::min(1.0, 0.5 * pitch / pitch_radius));
    const double contact_radius =
        pitch_radius * std::cos(half_angle) - 0.5 * t.element_thickness - t.wheel_clearance;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = wheel_rot;
    pose.translation() = Eigen::Vector3d(w.x, y, w.z);
    dMass m;
    dMassSetCylinderTotal(&m, w.mass, 3, w.radius, spec.width);
    Wheel wheel;
    wheel.role = w.role;
    wheel.body = addBody(pose, m);
    wheel.geom = addCylinder(wheel.body, contact_radius, spec.width);
    if (w.role == WheelRole::kIdler) {
      Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
      for (const Eigen::Vector2d& c : centres)
        centroid += c / static_cast<double>(centres.size());
      // The idler travels away from the centroid of the axles.
      const Eigen::Vector2d dir = (Eigen::Vector2d(w.x, w.z) - centroid).normalized();
      if (spec.tensioner_stiffness > 0.0) {
        // Spring tensioner: a hinge2 whose suspension (axis 1, the travel) is a spring-damper
        // with its rest point tension/stiffness further out, so the chain built around the
        // nominal idler position starts pretensioned.
        const double preload = spec.tension / spec.tensioner_stiffness;
        const Eigen::Vector3d out(w.x + preload * dir.x(), y, w.z + preload * dir.y());
        dBodySetPosition(wheel.body, out.x(), out.y(), out.z());
        wheel.hinge = dJointCreateHinge2(world_.world(), nullptr);
        dJointAttach(wheel.hinge, spec.carrier, wheel.body);
        dJointSetHinge2Anchor(wheel.hinge, out.x(), out.y(), out.z());
        const dReal axis1[3] = {dir.x(), 0.0, dir.y()};
        const dReal axis2[3] = {0.0, 1.0, 0.0};
        dJointSetHinge2Axes(wheel.hinge, axis1, axis2);
        dJointSetHinge2Param(wheel.hinge, dParamLoStop, 0.0);
        dJointSetHinge2Param(wheel.hinge, dParamHiStop, 0.0);
        const double h = world_.settings().step;
        const double hk = h * spec.tensioner_stiffness;
        dJointSetHinge2Param(wheel.hinge, dParamSuspensionERP, hk / (hk + t.tensioner_damping));
        dJointSetHinge2Param(wheel.hinge, dParamSuspensionCFM, 1.0 / (hk + t.tensioner_damping));
        dBodySetPosition(wheel.body, w.x, y, w.z);
      } else {
        // Constant-force tensioner: the idler slides along its travel (a PR joint: prismatic
        // inward axis, then the axle) pushed out by the pretension (applyPretension()), with
        // a stop just inside the built position and one at tensioner_travel. Whatever the
        // links' sinking into the wheels and the solver's stretch of the hinges take up, the
        // chain carries the pretension; loads from the ground cannot push the idler in.
        wheel.hinge = dJointCreatePR(world_.world(), nullptr);
        dJointAttach(wheel.hinge, spec.carrier, wheel.body);
        dJointSetPRAnchor(wheel.hinge, w.x, y, w.z);
        dJointSetPRAxis1(wheel.hinge, -dir.x(), 0.0, -dir.y());
        dJointSetPRAxis2(wheel.hinge, 0.0, 1.0, 0.0);
        dJointSetPRParam(wheel.hinge, dParamLoStop, -kInnerStopClearance);
        dJointSetPRParam(wheel.hinge, dParamHiStop, t.tensioner_travel);
        if (!loop->tensioner) loop->tension = spec.tension;
      }
      if (!loop->tensioner) {
        loop->tensioner = wheel.hinge;
        loop->idler = wheel.body;
        loop->tensioner_axis = Eigen::Vector3d(dir.x(), 0.0, dir.y());
        loop->preload =
            spec.tensioner_stiffness > 0.0 ? spec.tension / spec.tensioner_stiffness : 0.0;
      }
    } else {
      wheel.hinge = dJointCreateHinge(world_.world(), nullptr);
      dJointAttach(wheel.hinge, wheel.body, spec.carrier);
      dJointSetHingeAnchor(wheel.hinge, w.x, y, w.z);
      dJointSetHingeAxis(wheel.hinge, 0.0, 1.0, 0.0);
      if (w.role == WheelRole::kSprocket) {
        loop->sprocket = wheel.hinge;
        // Links seated on their pitch line (no wheel clearance) wrap the sprocket there and
        // run at its pitch radius. With clearance, bottom runs are driven at the contact radius
        // and wrapped elements at the pitch radius: the chain runs between the two (measured
        // on flat ground), so convert with their mean.
        loop->drive_radius =
            t.wheel_clearance <= 0.0 ? pitch_radius : 0.5 * (contact_radius + pitch_radius);
        dJointSetHingeParam(wheel.hinge, dParamFMax, spec.drive_torque);
        dJointSetHingeParam(wheel.hinge, dParamVel, 0.0);
      }
    }
    loop->wheels.push_back(wheel);
  }
  // Elements: origin on the pitch line mid-chord, x along the chain (counter-clockwise seen
  // from +y), z outward (grouser side), y = -world y for every element.
  const int n = spec.element_count;
  dMass em;
  dMassSetBoxTotal(&em, spec.element_mass, element_length, spec.width,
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
    e.plate = addBox(e.body, Eigen::Vector3d(element_length, spec.width, t.element_thickness),
                     Eigen::Vector3d::Zero());
    e.grouser =
        t.grouser_height > 0.0
            ? addBox(e.body, Eigen::Vector3d(t.grouser_thickness, spec.width, t.grouser_height),
                     Eigen::Vector3d(0.0, 0.0, 0.5 * (t.element_thickness + t.grouser_height)))
            : nullptr;
    loop->chain.push_back(e);
    loop->links.push_back(e.body);
  }
  // Element frames have y = -world y, so the hinge axis is body y.
  loop->plane_y = spec.y - spec.carrier_rest.y();
  loop->link_inv_mass = 1.0 / em.mass;
  loop->link_inv_inertia = 1.0 / em.I[1 * 4 + 1];
  building_flipper_ = -1;
  return hinges;
}

void ChainTrackModel::buildPair(const LoopSpec spec[2]) {
  pairs_.emplace_back();
  LoopPair& pair = pairs_.back();
  std::vector<Eigen::Vector2d> hinges[2];
  for (int side = 0; side < 2; ++side) {
    pair.loop[side].side = side;
    hinges[side] = buildLoopBodies(spec[side], &pair.loop[side]);
  }
  // Joints of the two tracks are created interleaved link by link, like the per-step rows in
  // prepareStep(): QuickStep sweeps joints in list order, and all of one track first biases
  // the solution towards it (a straight run then curves).
  const int n = spec[0].element_count;
  const double max_backbend = params_.track.max_backbend;
  for (int i = 0; i < n; ++i) {
    for (int side = 0; side < 2; ++side) {
      const LoopSpec& s = spec[side];
      Loop& loop = pair.loop[side];
      const std::vector<Eigen::Vector2d>& h = hinges[side];
      planar_.push_back(std::make_unique<PlanarJoint>(
          world_.world(), loop.chain[i].body, s.carrier, Eigen::Vector3d(0.0, -1.0, 0.0),
          Eigen::Vector3d(0.0, s.y - s.carrier_rest.y(), 0.0), Eigen::Vector3d(0.0, 1.0, 0.0)));
      const Eigen::Vector2d& at = h[(i + 1) % n];
      dJointID hinge = dJointCreateHinge(world_.world(), nullptr);
      dJointAttach(hinge, loop.chain[i].body, loop.chain[(i + 1) % n].body);
      dJointSetHingeAnchor(hinge, at.x(), s.y, at.y());
      dJointSetHingeAxis(hinge, 0.0, 1.0, 0.0);
      // Links bend freely around the wheels but resist backbend, as real track links do: an
      // unsupported run otherwise folds around a step edge like a rope. ODE measures the angle
      // from the built pose, positive when the chain wraps further (convex).
      const Eigen::Vector2d d0 = (h[(i + 1) % n] - h[i]).normalized();
      const Eigen::Vector2d d1 = (h[(i + 2) % n] - h[(i + 1) % n]).normalized();
      const double bend0 = std::atan2(d0.x() * d1.y() - d0.y() * d1.x(), d0.dot(d1));
      dJointSetHingeParam(hinge, dParamLoStop, -max_backbend - bend0);
      dJointSetHingeParam(hinge, dParamHiStop, 0.5 * M_PI - bend0);
      loop.hinges.push_back(hinge);
    }
  }
}

void ChainTrackModel::prepareStep() {
  const WorldSettings& ws = world_.settings();
  const double fps = 1.0 / ws.step;
  rampSetpoints();
  driveFlippers();
  applyWarmStart();
  applyPretension();
  if (params_.track.tensioner_inner_stop) addInnerStops();
  // Forward track speed turns each sprocket about +y (the bottom run moves backwards); the
  // flippers' belts run with their side's main track.
  for (const LoopPair& pair : pairs_) {
    for (const Loop& loop : pair.loop)
      dJointSetHingeParam(loop.sprocket, dParamVel, setpoint_[loop.side] / loop.drive_radius);
  }
  // Rows of the left and right tracks are interleaved link by link (as created): QuickStep
  // sweeps rows in creation order, and one track entirely first biases the solution towards it
  // (the robot then drifts to one side).
  for (const auto& joint : planar_)
    joint->addRows(world_, fps, ws.erp);

  const int chassis_hits = terrainContacts(chassis_geom_);
  chassis_contact_ = chassis_hits > 0;
  addTerrainContacts(chassis_hits, chassis_, ws.chassis_terrain, nullptr);
  wheel_contact_ = false;
  for (const LoopPair& pair : pairs_) {
    for (size_t k = 0; k < pair.loop[0].wheels.size(); ++k) {
      for (const Loop& loop : pair.loop) {
        const Wheel& w = loop.wheels[k];
        const int n = terrainContacts(w.geom);
        if (n > 0) {
          wheel_contact_ = true;
          addTerrainContacts(n, w.body, ws.default_material, nullptr);
        }
      }
    }
  }
  for (const LoopPair& pair : pairs_) {
    const size_t n_links = pair.loop[0].chain.size();
    for (size_t i = 0; i < n_links; ++i) {
      for (const Loop& loop : pair.loop) {
        const Element& e = loop.chain[i];
        const Eigen::Vector3d along = bodyRotation(e.body).col(0);
        for (dGeomID g : {e.grouser, e.plate}) {
          if (!g) continue;
          // Grousers are smaller than a voxel: they must not hook the voxel staircase of a
          // slope, only real edges.
          terrain_.setNormalMode(g == e.grouser ? OctreeTerrain::NormalMode::kSurfaceExceptEdges
                                                : OctreeTerrain::NormalMode::kKeepRobotFaces);
          const int n = terrainContacts(g);
          if (n > 0) addTerrainContacts(n, e.body, ws.track_terrain, &along);
        }
        terrain_.setNormalMode(OctreeTerrain::NormalMode::kKeepRobotFaces);
        for (const Wheel& w : loop.wheels) {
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
}

double ChainTrackModel::achievedTrackSpeed(int side) const {
  const Loop& loop = pairs_.front().loop[side];
  return dJointGetHingeAngleRate(loop.sprocket) * loop.drive_radius;
}

double ChainTrackModel::tensionerForce(int index) const {
  const Loop& loop = pairs_[index / 2].loop[index % 2];
  if (!loop.tensioner) return 0.0;
  const Eigen::Vector3d axis = bodyRotation(loop.carrier) * loop.tensioner_axis;
  const dJointFeedback& f = loop.tensioner_feedback;
  // Body 2 is the idler: the joint's force on it along its travel (the spring, or the stops of
  // a constant-force tensioner) plus the constant pretension force.
  return loop.tension + f.f2[0] * axis.x() + f.f2[1] * axis.y() + f.f2[2] * axis.z();
}

void ChainTrackModel::planarErrors(double* offset, double* angle) const {
  *offset = 0.0;
  *angle = 0.0;
  for (const auto& joint : planar_) {
    *offset = std::max(*offset, std::abs(joint->offset()));
    *angle = std::max(*angle, std::abs(joint->angularError()));
  }
}

double ChainTrackModel::tensionerTravel(int index) const {
  return travelOf(pairs_[index / 2].loop[index % 2]);
}

double ChainTrackModel::travelOf(const Loop& loop) {
  if (!loop.tensioner) return 0.0;
  if (dJointGetType(loop.tensioner) == dJointTypePR) return dJointGetPRPosition(loop.tensioner);
  dVector3 a1, a2, axis;
  dJointGetHinge2Anchor(loop.tensioner, a1);
  dJointGetHinge2Anchor2(loop.tensioner, a2);
  dJointGetHinge2Axis1(loop.tensioner, axis);
  // Anchor 1 (carrier) is the spring's rest point, preload outside the built idler position.
  return loop.preload -
         ((a1[0] - a2[0]) * axis[0] + (a1[1] - a2[1]) * axis[1] + (a1[2] - a2[2]) * axis[2]);
}

std::vector<double> ChainTrackModel::loopHingeGaps(int index) const {
  std::vector<double> out;
  for (dJointID h : pairs_[index / 2].loop[index % 2].hinges)
    out.push_back(hingeGap(h));
  return out;
}

double ChainTrackModel::loopHingeGapSum(int index) const {
  double sum = 0.0;
  for (dJointID h : pairs_[index / 2].loop[index % 2].hinges)
    sum += hingeGap(h);
  return sum;
}

double ChainTrackModel::loopHingeError(int index) const {
  double worst = 0.0;
  for (dJointID h : pairs_[index / 2].loop[index % 2].hinges)
    worst = std::max(worst, hingeGap(h));
  return worst;
}

double ChainTrackModel::maxHingeError() const {
  double worst = 0.0;
  for (int loop = 0; loop < loopCount(); ++loop)
    worst = std::max(worst, loopHingeError(loop));
  return worst;
}

bool ChainTrackModel::isWheel(dBodyID body) const {
  for (const LoopPair& pair : pairs_) {
    for (const Loop& loop : pair.loop) {
      for (const Wheel& w : loop.wheels) {
        if (w.body == body) return true;
      }
    }
  }
  return false;
}

}  // namespace tracked_planner::physics
