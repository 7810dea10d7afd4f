#include "tracked_planner/terrain/mesh_voxelizer.h"

#include <algorithm>
#include <cmath>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/voxel_insert.h"

namespace tracked_planner::terrain {

void voxelizeMesh(const TriangleMesh& mesh, const MapLoadOptions& options, octomap::OcTree& tree) {
  validateTransformOptions(options);
  // Samples each triangle on a barycentric lattice finer than a third of a voxel, so every
  // voxel the surface crosses receives a sample; cheaper than exact box-triangle tests and
  // exact enough at the map resolution.
  const double spacing = options.resolution / 3.0;
  for (const auto& tri : mesh.triangles) {
    const Eigen::Vector3d a = transformPoint(tri[0], options);
    const Eigen::Vector3d b = transformPoint(tri[1], options);
    const Eigen::Vector3d c = transformPoint(tri[2], options);
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n - i; ++j) {
        const double u = static_cast<double>(i) / n;
        const double v = static_cast<double>(j) / n;
        insertOccupied(tree, a + u * (b - a) + v * (c - a));
      }
    }
  }
}

std::shared_ptr<octomap::OcTree> loadMesh(const std::string& path, const MapLoadOptions& options) {
  validateTransformOptions(options);
  const TriangleMesh mesh = readStl(path);
  auto tree = std::make_shared<octomap::OcTree>(options.resolution);
  voxelizeMesh(mesh, options, *tree);
  finishInsertion(*tree);
  return tree;
}

}  // namespace tracked_planner::terrain
