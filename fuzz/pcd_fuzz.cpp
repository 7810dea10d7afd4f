// libFuzzer target: a .pcd point cloud through terrain::loadMap, at the default options and
// with the voxel-grid filter on (point_cloud_target.h).
#include <cstddef>
#include <cstdint>

#include "point_cloud_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tracked_planner::fuzz::loadPointCloudInput(data, size, ".pcd");
  return 0;
}
