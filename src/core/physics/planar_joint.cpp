#include "tracked_planner/physics/planar_joint.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "tracked_planner/physics/ode_body.h"
#include "tracked_planner/physics/ode_world.h"

namespace tracked_planner::physics {

PlanarJoint::PlanarJoint(dWorldID world, dBodyID element, dBodyID frame,
                         const Eigen::Vector3d& normal_frame, const Eigen::Vector3d& anchor_frame,
                         const Eigen::Vector3d& axis_element)
    : world_(world),
      element_(element),
      frame_(frame),
      normal_frame_(normal_frame.normalized()),
      anchor_frame_(anchor_frame),
      axis_element_(axis_element.normalized()) {
  motor_ = dJointCreateAMotor(world_, nullptr);
  dJointAttach(motor_, element_, frame_);
  dJointSetAMotorMode(motor_, dAMotorUser);
  dJointSetAMotorNumAxes(motor_, 2);
  // Two unit axes spanning the plane, fixed to body 2 (ODE takes them in world coordinates).
  const Eigen::Vector3d seed =
      std::abs(normal_frame_.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u_local = normal_frame_.cross(seed).normalized();
  const Eigen::Vector3d w_local = normal_frame_.cross(u_local);
  const Eigen::Matrix3d r2 = bodyRotation(frame_);
  const Eigen::Vector3d u = r2 * u_local;
  const Eigen::Vector3d w = r2 * w_local;
  dJointSetAMotorAxis(motor_, 0, 2, u.x(), u.y(), u.z());
  dJointSetAMotorAxis(motor_, 1, 2, w.x(), w.y(), w.z());
  dJointSetAMotorParam(motor_, dParamFMax, dInfinity);
  dJointSetAMotorParam(motor_, dParamFMax2, dInfinity);
  dJointSetAMotorParam(motor_, dParamVel, 0.0);
  dJointSetAMotorParam(motor_, dParamVel2, 0.0);
}

void PlanarJoint::geometry(Eigen::Vector3d* n, Eigen::Vector3d* a, Eigen::Vector3d* p1,
                           Eigen::Vector3d* p2) const {
  const Eigen::Matrix3d r2 = bodyRotation(frame_);
  *p1 = bodyPosition(element_);
  *p2 = bodyPosition(frame_);
  *n = r2 * normal_frame_;
  *a = *p2 + r2 * anchor_frame_;
}

double PlanarJoint::offset() const {
  Eigen::Vector3d n, a, p1, p2;
  geometry(&n, &a, &p1, &p2);
  return n.dot(p1 - a);
}

double PlanarJoint::angularError() const {
  const Eigen::Vector3d a1 = bodyRotation(element_) * axis_element_;
  const Eigen::Vector3d n = bodyRotation(frame_) * normal_frame_;
  return std::atan2(a1.cross(n).norm(), a1.dot(n));
}

void PlanarJoint::addRows(OdeWorld& world, double fps, double erp) {
  Eigen::Vector3d n, a, p1, p2;
  geometry(&n, &a, &p1, &p2);
  const double k = fps * erp;
  const double c = n.dot(p1 - a);
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    dContact contact{};
    contact.surface.mode = dContactMotionN;  // frictionless: mu = 0 gives the normal row only
    contact.surface.mu = 0.0;
    // Normal +n: n.v1 - n.v2 + ... >= -k c ; normal -n: the DESIGN row, <= side.
    contact.surface.motionN = -sign * k * c;
    contact.geom.pos[0] = p1.x();
    contact.geom.pos[1] = p1.y();
    contact.geom.pos[2] = p1.z();
    contact.geom.normal[0] = sign * n.x();
    contact.geom.normal[1] = sign * n.y();
    contact.geom.normal[2] = sign * n.z();
    contact.geom.depth = 0.0;
    world.addContactJoint(contact, element_, frame_);
  }
  const Eigen::Vector3d a1 = bodyRotation(element_) * axis_element_;
  const Eigen::Vector3d e = a1.cross(n);
  dVector3 u, w;
  dJointGetAMotorAxis(motor_, 0, u);
  dJointGetAMotorAxis(motor_, 1, w);
  dJointSetAMotorParam(motor_, dParamVel, k * Eigen::Vector3d(u[0], u[1], u[2]).dot(e));
  dJointSetAMotorParam(motor_, dParamVel2, k * Eigen::Vector3d(w[0], w[1], w[2]).dot(e));
}

PlanarJoint::Row PlanarJoint::translationalRow(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                               const Eigen::Vector3d& n, double c, double k) {
  Row row;
  row.J.segment<3>(0) = -n;
  row.J.segment<3>(3).setZero();
  row.J.segment<3>(6) = n;
  row.J.segment<3>(9) = n.cross(p2 - p1);
  row.rhs = k * c;  // J v = k c  <=>  dc/dt = -k c
  return row;
}

PlanarJoint::Row PlanarJoint::rotationalRow(const Eigen::Vector3d& u, const Eigen::Vector3d& a1,
                                            const Eigen::Vector3d& n, double k) {
  Row row;
  row.J.segment<3>(0).setZero();
  row.J.segment<3>(3) = u;
  row.J.segment<3>(6).setZero();
  row.J.segment<3>(9) = -u;
  row.rhs = k * u.dot(a1.cross(n));
  return row;
}

}  // namespace tracked_planner::physics
