#pragma once

#include <sstream>
#include <string>

#include <Eigen/Core>

namespace tracked_planner {

/// @brief "(x, y, z)" with four significant digits, for error messages about points.
inline std::string pointText(const Eigen::Vector3d& p) {
  std::ostringstream os;
  os.precision(4);
  os << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return os.str();
}

}  // namespace tracked_planner
