#include "tracked_planner/traversability/normal_estimation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "tracked_planner/traversability/column_offsets.h"

namespace tracked_planner::traversability {

SurfaceNormals estimateNormals(const Surface& surface, const OccupancyColumns& columns,
                               const TraversabilitySettings& settings) {
  const size_t n = surface.size();
  SurfaceNormals out;
  out.normals.assign(n, Eigen::Vector3f::Zero());
  out.roughness.assign(n, std::numeric_limits<float>::infinity());
  out.neighbours.assign(n, 0);

  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.resize(n);
  for (size_t i = 0; i < n; ++i) {
    cloud[i].x = surface.points[i].x();
    cloud[i].y = surface.points[i].y();
    cloud[i].z = surface.points[i].z();
  }

  const float radius = static_cast<float>(settings.normal_radius);
  const float r2 = radius * radius;
  const auto offsets = columnOffsetsWithin(settings.normal_radius, columns.resolution());
  const int ny = columns.sizeY();
  pcl::Indices indices;
  indices.reserve(offsets.size() * 2);
  Eigen::Matrix3f covariance;
  Eigen::Vector4f centroid;

  for (size_t i = 0; i < n; ++i) {
    const int cx = static_cast<int>(surface.column[i] / ny);
    const int cy = static_cast<int>(surface.column[i] % ny);
    const Eigen::Vector3f& p = surface.points[i];
    indices.clear();
    for (const auto& o : offsets) {
      if (!columns.contains(cx + o.dx, cy + o.dy)) continue;
      const size_t col = columns.index(cx + o.dx, cy + o.dy);
      const float dxy2 = static_cast<float>(o.distance * o.distance);
      for (uint32_t j = surface.column_begin[col]; j < surface.column_begin[col + 1]; ++j) {
        const float dz = surface.points[j].z() - p.z();
        if (dxy2 + dz * dz <= r2) indices.push_back(static_cast<pcl::index_t>(j));
      }
    }
    out.neighbours[i] = static_cast<uint16_t>(std::min<size_t>(indices.size(), 0xFFFF));
    if (static_cast<int>(indices.size()) < settings.min_normal_neighbours) continue;
    if (pcl::computeMeanAndCovarianceMatrix(cloud, indices, covariance, centroid) == 0) continue;
    float eigenvalue = 0.0F;
    Eigen::Vector3f normal;
    pcl::eigen33(covariance, eigenvalue, normal);
    if (!normal.allFinite() || normal.norm() < 0.5F) continue;
    normal.normalize();
    if (normal.z() < 0.0F) normal = -normal;  // viewpoint above: surfaces face up
    out.normals[i] = normal;
    out.roughness[i] = std::sqrt(std::max(eigenvalue, 0.0F));
  }
  return out;
}

}  // namespace tracked_planner::traversability
