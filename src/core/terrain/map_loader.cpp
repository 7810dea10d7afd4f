#include "tracked_planner/terrain/map_loader.h"

#include <sys/stat.h>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/builtin_worlds.h"
#include "tracked_planner/terrain/mesh_voxelizer.h"
#include "tracked_planner/terrain/octree_io.h"
#include "tracked_planner/terrain/path_utils.h"
#include "tracked_planner/terrain/point_cloud_loader.h"
#include "tracked_planner/terrain/scan_source.h"
#include "tracked_planner/terrain/voxel_insert.h"

namespace tracked_planner::terrain {

namespace {

constexpr const char* kBuiltinPrefix = "builtin:";

std::shared_ptr<octomap::OcTree> loadSensorMap(const std::string& source,
                                               const MapLoadOptions& options) {
  if (isScanSource(source)) {
    validateTransformOptions(options);
    const auto cloud = loadScanCloud(source);
    if (cloud.empty()) throw Error(Status::kInvalidInput, source + ": the scan has no points");
    auto tree = std::make_shared<octomap::OcTree>(options.resolution);
    for (const auto& p : cloud.points)
      insertOccupied(*tree, Eigen::Vector3d(p.x, p.y, p.z));
    finishInsertion(*tree);
    return tree;
  }
  struct stat info {};
  if (stat(source.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) {
    throw Error(Status::kInvalidInput, source + ": no such file");
  }
  const std::string ext = lowerExtension(source);
  if (ext == ".bt" || ext == ".ot") return readOctreeFile(source);
  if (ext == ".pcd" || ext == ".ply") return loadPointCloud(source, options);
  if (ext == ".stl") return loadMesh(source, options);
  throw Error(Status::kInvalidInput, source + ": unknown map format '" + ext +
                                         "' (use .bt, .ot, .pcd, .ply, .stl or builtin:NAME)");
}

}  // namespace

std::shared_ptr<octomap::OcTree> loadMap(const std::string& source, const MapLoadOptions& options) {
  if (source.rfind(kBuiltinPrefix, 0) == 0) {
    return makeBuiltinWorld(source.substr(std::string(kBuiltinPrefix).size()), options.resolution)
        .tree;
  }
  auto tree = loadSensorMap(source, options);
  if (options.condition) conditionMap(*tree, options.conditioning);
  return tree;
}

}  // namespace tracked_planner::terrain
