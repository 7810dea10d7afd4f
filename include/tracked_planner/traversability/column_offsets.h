#pragma once

#include <cmath>
#include <cstdlib>
#include <numeric>
#include <vector>

namespace tracked_planner::traversability {

/// @brief A horizontal offset between columns, with its metric length.
struct ColumnOffset {
  int dx = 0;             ///< @brief Columns along x.
  int dy = 0;             ///< @brief Columns along y.
  double distance = 0.0;  ///< @brief Metric length (m).
};

/// @brief All column offsets whose centre distance is at most `radius` (m), (0, 0) included.
inline std::vector<ColumnOffset> columnOffsetsWithin(double radius, double resolution) {
  std::vector<ColumnOffset> out;
  const int n = static_cast<int>(std::floor(radius / resolution + 1e-9));
  for (int dx = -n; dx <= n; ++dx) {
    for (int dy = -n; dy <= n; ++dy) {
      const double d = std::hypot(dx, dy) * resolution;
      if (d <= radius + 1e-9) out.push_back({dx, dy, d});
    }
  }
  return out;
}

/// @brief Primitive offsets (gcd(|dx|, |dy|) = 1) within `radius_voxels`: the edge directions
/// of the terrain graph. Non-primitive ones are sums of shorter collinear edges, so skipping
/// them loses no path length and halves the edge count.
inline std::vector<ColumnOffset> primitiveOffsetsWithin(double radius_voxels, double resolution) {
  std::vector<ColumnOffset> out;
  const int n = static_cast<int>(std::floor(radius_voxels + 1e-9));
  for (int dx = -n; dx <= n; ++dx) {
    for (int dy = -n; dy <= n; ++dy) {
      if (std::gcd(std::abs(dx), std::abs(dy)) != 1) continue;
      const double d = std::hypot(dx, dy);
      if (d <= radius_voxels + 1e-9) out.push_back({dx, dy, d * resolution});
    }
  }
  return out;
}

}  // namespace tracked_planner::traversability
