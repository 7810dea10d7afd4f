#pragma once

#include <ode/ode.h>
#include <Eigen/Core>

namespace tracked_planner::physics {

/// @brief Rotation part of a body's pose (ODE stores it row-major, 3x4).
inline Eigen::Matrix3d bodyRotation(dBodyID body) {
  const dReal* r = dBodyGetRotation(body);
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

/// @brief Position of a body.
inline Eigen::Vector3d bodyPosition(dBodyID body) {
  const dReal* p = dBodyGetPosition(body);
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

}  // namespace tracked_planner::physics
