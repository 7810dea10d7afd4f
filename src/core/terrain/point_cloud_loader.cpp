#include "tracked_planner/terrain/point_cloud_loader.h"

#include <cmath>

#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/path_utils.h"
#include "tracked_planner/terrain/voxel_insert.h"

namespace tracked_planner::terrain {

std::shared_ptr<octomap::OcTree> loadPointCloud(const std::string& path,
                                                const MapLoadOptions& options) {
  validateTransformOptions(options);
  // PCL reports read errors on stderr in several lines; we report one line ourselves.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  const std::string ext = lowerExtension(path);
  int rc = -1;
  try {
    if (ext == ".pcd") {
      rc = pcl::io::loadPCDFile(path, cloud);
    } else if (ext == ".ply") {
      rc = pcl::io::loadPLYFile(path, cloud);
    } else {
      throw Error(Status::kInvalidInput, path + ": not a point cloud (.pcd or .ply)");
    }
  } catch (const pcl::PCLException& e) {
    throw Error(Status::kInvalidInput, path + ": cannot read point cloud: " + e.what());
  }
  if (rc < 0) throw Error(Status::kInvalidInput, path + ": cannot read point cloud");

  pcl::PointCloud<pcl::PointXYZ>::Ptr finite(new pcl::PointCloud<pcl::PointXYZ>);
  finite->reserve(cloud.size());
  for (const auto& p : cloud.points) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) finite->push_back(p);
  }
  if (finite->empty()) {
    throw Error(Status::kInvalidInput, path + ": point cloud has no finite point (" +
                                           std::to_string(cloud.size()) + " points read)");
  }
  if (options.voxel_filter > 0.0) {
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    const auto leaf = static_cast<float>(options.voxel_filter);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.setInputCloud(finite);
    pcl::PointCloud<pcl::PointXYZ>::Ptr filtered(new pcl::PointCloud<pcl::PointXYZ>);
    grid.filter(*filtered);
    finite = filtered;
  }

  auto tree = std::make_shared<octomap::OcTree>(options.resolution);
  for (const auto& p : finite->points) {
    insertOccupied(*tree, transformPoint(Eigen::Vector3d(p.x, p.y, p.z), options));
  }
  finishInsertion(*tree);
  return tree;
}

}  // namespace tracked_planner::terrain
