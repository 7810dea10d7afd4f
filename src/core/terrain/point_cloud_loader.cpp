#include "tracked_planner/terrain/point_cloud_loader.h"

#include <cmath>
#include <cstdint>
#include <fstream>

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
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw Error(Status::kInvalidInput, path + ": " + why);
}

// PCL 1.13 dereferences an empty mapping when a PCD header announces no points (an empty or
// text file parses as such), so the header is checked before PCL reads the data.
void checkPcdHeader(const std::string& path) {
  pcl::PCLPointCloud2 header;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  int data_type = 0;
  unsigned int data_index = 0;
  pcl::PCDReader reader;
  if (reader.readHeader(path, header, origin, orientation, version, data_type, data_index) < 0) {
    fail(path, "malformed PCD header");
  }
  if (static_cast<std::uint64_t>(header.width) * header.height == 0) {
    fail(path, "point cloud is empty (the PCD header announces no points)");
  }
  for (const char* axis : {"x", "y", "z"}) {
    if (pcl::getFieldIndex(header, axis) < 0) fail(path, std::string("PCD has no field ") + axis);
  }
}

// Rejects files that are not PLY before PCL's parser sees them.
void checkPlyMagic(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::string magic;
  if (!std::getline(file, magic) || magic.rfind("ply", 0) != 0) fail(path, "not a PLY file");
}

}  // namespace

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
      checkPcdHeader(path);
      rc = pcl::io::loadPCDFile(path, cloud);
    } else if (ext == ".ply") {
      checkPlyMagic(path);
      rc = pcl::io::loadPLYFile(path, cloud);
    } else {
      fail(path, "not a point cloud (.pcd or .ply)");
    }
  } catch (const pcl::PCLException& e) {
    fail(path, std::string("cannot read point cloud: ") + e.what());
  }
  if (rc < 0) fail(path, "cannot read point cloud");

  pcl::PointCloud<pcl::PointXYZ>::Ptr finite(new pcl::PointCloud<pcl::PointXYZ>);
  finite->reserve(cloud.size());
  for (const auto& p : cloud.points) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) finite->push_back(p);
  }
  if (finite->empty()) {
    fail(path, "point cloud has no finite point (" + std::to_string(cloud.size()) + " read)");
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
