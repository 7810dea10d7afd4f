#include "tracked_planner/terrain/mesh_voxelizer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/voxel_insert.h"

namespace tracked_planner::terrain {
namespace {

// Lattice divisions of a triangle: every lattice edge is at most `spacing` long.
double divisions(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                 double spacing) {
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  return std::max(1.0, std::ceil(longest / spacing));
}

}  // namespace

void voxelizeMesh(const TriangleMesh& mesh, const MapLoadOptions& options, octomap::OcTree& tree,
                  double max_samples) {
  validateTransformOptions(options);
  // Samples each triangle on a barycentric lattice finer than a third of a voxel, so every
  // voxel the surface crosses receives a sample; cheaper than exact box-triangle tests and
  // exact enough at the map resolution.
  const double spacing = options.resolution / 3.0;
  std::vector<std::array<Eigen::Vector3d, 3>> transformed;
  transformed.reserve(mesh.triangles.size());
  // The work is counted before any is done: a vertex far away (or a huge scale) would make a
  // triangle cost billions of samples, which is a refused input, not a hang.
  double samples = 0.0;
  for (const auto& tri : mesh.triangles) {
    std::array<Eigen::Vector3d, 3> t;
    for (int v = 0; v < 3; ++v) {
      t[v] = transformPoint(tri[v], options);
      if (!inOctreeRange(tree, t[v])) {
        std::ostringstream what;
        what << "mesh vertex (" << t[v].x() << ", " << t[v].y() << ", " << t[v].z()
             << ") is outside the octree's range of +/-" << octreeHalfExtent(tree.getResolution())
             << " m at resolution " << tree.getResolution() << " m";
        throw Error(Status::kInvalidInput, what.str());
      }
    }
    const double n = divisions(t[0], t[1], t[2], spacing);
    samples += (n + 1.0) * (n + 2.0) / 2.0;
    transformed.push_back(t);
  }
  if (samples > max_samples) {
    std::ostringstream what;
    what << "mesh needs " << samples << " surface samples at resolution " << options.resolution
         << " m, more than the limit of " << max_samples << " (triangles too large)";
    throw Error(Status::kInvalidInput, what.str());
  }
  const float occupied = tree.getClampingThresMaxLog();
  octomap::OcTreeKey last;
  bool has_last = false;
  for (const auto& [a, b, c] : transformed) {
    const int n = static_cast<int>(divisions(a, b, c, spacing));  // bounded by the limit
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n - i; ++j) {
        const double u = static_cast<double>(i) / n;
        const double v = static_cast<double>(j) / n;
        const Eigen::Vector3d p = a + u * (b - a) + v * (c - a);
        // p is a convex combination of checked vertices, so OctoMap's int conversion is safe;
        // only rounding at the cube's very edge can fall outside.
        octomap::OcTreeKey key;
        if (!tree.coordToKeyChecked(p.x(), p.y(), p.z(), key)) continue;
        // Neighbouring samples mostly share a voxel: skip the tree descent for those.
        if (has_last && key == last) continue;
        tree.setNodeValue(key, occupied, /*lazy_eval=*/true);
        last = key;
        has_last = true;
      }
    }
  }
}

std::shared_ptr<octomap::OcTree> loadMesh(const std::string& path, const MapLoadOptions& options,
                                          double max_samples) {
  validateTransformOptions(options);
  const TriangleMesh mesh = readStl(path);
  auto tree = std::make_shared<octomap::OcTree>(options.resolution);
  try {
    voxelizeMesh(mesh, options, *tree, max_samples);
  } catch (const Error& e) {
    throw Error(e.status(), path + ": " + e.what());
  }
  finishInsertion(*tree);
  return tree;
}

}  // namespace tracked_planner::terrain
