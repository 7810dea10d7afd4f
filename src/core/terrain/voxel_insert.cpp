#include "tracked_planner/terrain/voxel_insert.h"

#include <cmath>
#include <sstream>
#include <string>

#include "tracked_planner/common/status.h"

namespace tracked_planner::terrain {

void validateTransformOptions(const MapLoadOptions& options) {
  if (!std::isfinite(options.resolution) || options.resolution <= 0.0) {
    throw Error(Status::kInvalidInput, "resolution must be finite and positive, got " +
                                           std::to_string(options.resolution));
  }
  if (!std::isfinite(options.scale) || options.scale <= 0.0) {
    throw Error(Status::kInvalidInput,
                "scale must be finite and positive, got " + std::to_string(options.scale));
  }
  if (!options.translate.allFinite()) {
    throw Error(Status::kInvalidInput, "translation must be finite");
  }
  if (!std::isfinite(options.voxel_filter) || options.voxel_filter < 0.0) {
    throw Error(Status::kInvalidInput, "voxel filter leaf must be finite and >= 0");
  }
}

Eigen::Vector3d transformPoint(const Eigen::Vector3d& p, const MapLoadOptions& options) {
  return p * options.scale + options.translate;
}

double octreeHalfExtent(double resolution) {
  return 32768.0 * resolution;
}

bool inOctreeRange(const octomap::OcTree& tree, const Eigen::Vector3d& p) {
  // In voxel units, so the comparison is exact where OctoMap's floor() decides.
  const Eigen::Vector3d scaled = p / tree.getResolution();
  for (int axis = 0; axis < 3; ++axis) {
    // Written so that NaN fails too.
    if (!(scaled[axis] >= -32768.0 && scaled[axis] < 32768.0)) return false;
  }
  return true;
}

void insertOccupied(octomap::OcTree& tree, const Eigen::Vector3d& p) {
  if (!inOctreeRange(tree, p)) {
    std::ostringstream what;
    what << "point (" << p.x() << ", " << p.y() << ", " << p.z()
         << ") is outside the octree's range of +/-" << octreeHalfExtent(tree.getResolution())
         << " m at resolution " << tree.getResolution() << " m";
    throw Error(Status::kInvalidInput, what.str());
  }
  octomap::OcTreeKey key;
  if (!tree.coordToKeyChecked(p.x(), p.y(), p.z(), key)) return;  // rounding at the very edge
  // Lazy: inner nodes are recomputed once in finishInsertion().
  tree.setNodeValue(key, tree.getClampingThresMaxLog(), /*lazy_eval=*/true);
}

void finishInsertion(octomap::OcTree& tree) {
  tree.updateInnerOccupancy();
  tree.prune();
}

}  // namespace tracked_planner::terrain
