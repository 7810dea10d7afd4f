#pragma once

#include <cmath>

#include <Eigen/Core>

namespace tracked_planner {

/// @brief Heading (rad) of a rotation: where its x axis points in the horizontal plane.
inline double headingOf(const Eigen::Matrix3d& rotation) {
  return std::atan2(rotation(1, 0), rotation(0, 0));
}

}  // namespace tracked_planner
