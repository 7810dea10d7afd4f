#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <octomap/OcTree.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <Eigen/Core>

namespace tracked_planner::terrain {

/// @brief What a simulated lidar scan of a world looks like (see docs/architecture.md, "Scanned
/// worlds").
struct ScanSettings {
  /// Sample spacing (m) on every exposed face; a source world is voxelised at this size.
  double spacing = 0.025;
  /// In-face jitter of a sample, as a fraction of `spacing` (0: a regular grid, 1: anywhere in
  /// its cell).
  double jitter = 1.0;
  /// Gaussian noise (standard deviation, m) along the face normal: a range error.
  double noise = 0.0;
  /// Probability that a sample is lost.
  double dropout = 0.0;
  /// Stray returns above the surface, as a fraction of the kept samples.
  double stray = 0.0;
  /// Highest a stray return floats above the sample it was drawn from (m).
  double stray_height = 1.0;
  /// Occlusion shadows: only faces the sensor sees through free space are sampled.
  bool occlusion = false;
  /// Sensor position for occlusion and range (m).
  Eigen::Vector3d sensor{0.0, 0.0, 1.0};
  /// Largest sensor range (m); 0 for none.
  double range = 0.0;
  /// Vertical shift (m) of every sample: where the surface falls inside the voxels.
  double dz = 0.0;
  /// Seed of the generator: the same settings and world give the same cloud.
  std::uint64_t seed = 1;
};

/// @brief Throws Error(kInvalidInput) naming the first unusable setting.
void validateScanSettings(const ScanSettings& settings);

/// @brief Parses `k=v,...` (keys: spacing, jitter, noise, dropout, stray, stray_height,
/// occlusion, sensor_x, sensor_y, sensor_z, range, dz, seed) over the defaults; throws
/// Error(kInvalidInput) on unknown keys and bad values.
ScanSettings parseScanSettings(const std::string& params);

/// @brief Samples a lidar-like point cloud of the occupied surface of `world`.
///
/// Every face of an occupied voxel whose neighbour is free (or unknown) and that someone could
/// see is sampled once per `spacing` x `spacing` cell (downward faces only with ground within
/// 5 m below them, so the underside of a ground plate stays unseen), then perturbed and
/// thinned as `settings` says. Deterministic for a given seed.
pcl::PointCloud<pcl::PointXYZ> simulateScan(const octomap::OcTree& world,
                                            const ScanSettings& settings);

}  // namespace tracked_planner::terrain
