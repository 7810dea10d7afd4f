#pragma once

#include <ode/ode.h>
#include <Eigen/Core>

namespace tracked_planner::physics {

class OdeWorld;

/// @brief Holds body 1 (a track element) on a plane carried by body 2 (the track frame).
///
/// Removes one translational and two rotational DOF in the same LCP step as every other joint,
/// built only from what stock ODE 0.16 exposes:
/// - translational row (DESIGN.md section 1): J1l = -n, J1a = 0, J2l = n, J2a = n x (p2 - p1),
///   c = n.p1 - n.a. Made of two frictionless contact joints created every step at body 1's
///   origin with normals +n and -n, depth 0, and dContactMotionN = -/+ (ERP/h) c. ODE builds a
///   contact row as J1 = (nc, (pos - p1) x nc) = (nc, 0), J2 = (-nc, nc x (p1 - p2)) with
///   rhs = motionN, lo = 0 (joints/contact.cpp), so the -n contact is exactly the row above and
///   the pair makes it bilateral with Baumgarte correction dc/dt = -(ERP/h) c.
/// - two rotational rows as in the piston joint: an AMotor (dAMotorUser) with two axes u, w fixed
///   to body 2 (rel = 2) spanning the plane, FMax = dInfinity and Vel = (ERP/h) u.(a1 x n), the
///   misalignment correction; ODE's limit-motor row is J1a = u, J2a = -u, rhs = Vel, unbounded.
class PlanarJoint {
 public:
  /// @brief One constraint row as ODE assembles it (J1l, J1a, J2l, J2a) with its right-hand side.
  struct Row {
    Eigen::Matrix<double, 12, 1> J;
    double rhs = 0.0;
  };

  /// @brief Creates the AMotor between `element` and `frame` (both non-null, already posed).
  ///
  /// `normal_frame` / `anchor_frame`: the plane in body 2's frame; `axis_element`: body 1's axis
  /// that must stay parallel to the normal.
  PlanarJoint(dWorldID world, dBodyID element, dBodyID frame, const Eigen::Vector3d& normal_frame,
              const Eigen::Vector3d& anchor_frame, const Eigen::Vector3d& axis_element);

  /// @brief Adds this step's translational contact pair to `group` and sets the AMotor targets.
  void addRows(OdeWorld& world, double fps, double erp);

  /// @brief Plane offset c = n.(p1 - a) of the element origin (m, signed).
  double offset() const;
  /// @brief Angle between the element axis and the plane normal (rad).
  double angularError() const;

  /// @brief World-frame plane normal n, anchor a, element origin p1 and frame origin p2.
  void geometry(Eigen::Vector3d* n, Eigen::Vector3d* a, Eigen::Vector3d* p1,
                Eigen::Vector3d* p2) const;

  /// @brief The translational row of DESIGN.md for positions p1, p2 and normal n (rhs for c, k).
  static Row translationalRow(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                              const Eigen::Vector3d& n, double c, double k);
  /// @brief The rotational row about plane axis u (rhs for element axis a1, normal n, k).
  static Row rotationalRow(const Eigen::Vector3d& u, const Eigen::Vector3d& a1,
                           const Eigen::Vector3d& n, double k);

  /// @brief The AMotor (for inspection).
  dJointID motor() const { return motor_; }

 private:
  dWorldID world_;
  dBodyID element_;
  dBodyID frame_;
  dJointID motor_;
  Eigen::Vector3d normal_frame_;
  Eigen::Vector3d anchor_frame_;
  Eigen::Vector3d axis_element_;
};

}  // namespace tracked_planner::physics
