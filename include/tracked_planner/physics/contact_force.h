#pragma once

#include <ode/ode.h>
#include <Eigen/Core>

namespace tracked_planner::physics {

/// @brief One contact's solved force on its robot body over one ODE step (recorded by
/// OdeWorld::setRecordContactForces).
struct ContactForce {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< Contact point (world).
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    ///< Contact normal as solved (world, unit).
  Eigen::Vector3d force = Eigen::Vector3d::Zero();     ///< Force on `body` (N, world).
  dBodyID body = nullptr;   ///< The robot body (b1 of OdeWorld::addContact).
  dBodyID other = nullptr;  ///< The other robot body; null for the terrain.
  dGeomID geom = nullptr;   ///< The geom of `body` in contact.
};

}  // namespace tracked_planner::physics
