#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace tracked_planner::terrain {

/// @brief A triangle soup, as read from an STL file.
struct TriangleMesh {
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
};

/// @brief Reads a binary or ASCII STL file.
///
/// Throws Error(kInvalidInput) for a file that is neither (a text file named .stl), a binary
/// file whose size does not match its triangle count, non-finite vertices, or no triangles.
TriangleMesh readStl(const std::string& path);

}  // namespace tracked_planner::terrain
