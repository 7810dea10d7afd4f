#include "tracked_planner/terrain/surface_placement.h"
#include "tracked_planner/common/point_text.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "tracked_planner/common/status.h"

namespace tracked_planner::terrain {
namespace {

[[noreturn]] void invalidStart(const std::string& why) {
  throw Error(Status::kInvalidStart, why);
}

}  // namespace

PlacedPoint placeOnSurface(const octomap::OcTree& tree, const Eigen::Vector3d& point,
                           const PlacementOptions& options) {
  if (!point.allFinite()) invalidStart("start " + pointText(point) + " is not finite");
  for (double v : {options.tolerance, options.radius, options.max_step, options.clearance}) {
    if (!std::isfinite(v) || v < 0.0) {
      throw Error(Status::kInvalidInput, "start placement options must be finite and >= 0");
    }
  }
  if (tree.size() == 0) invalidStart("the map is empty");
  double x0, y0, z0, x1, y1, z1;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  if (point.x() < x0 || point.x() > x1 || point.y() < y0 || point.y() > y1) {
    std::ostringstream os;
    os.precision(4);
    os << "start " << pointText(point) << " is off the map [" << x0 << ", " << x1 << "] x [" << y0
       << ", " << y1 << "]";
    invalidStart(os.str());
  }
  // A dense occupancy block over the disc's columns, from below the lowest admissible top to
  // the clearance above the highest.
  const double res = tree.getResolution();
  const double reach = std::max(options.radius, 0.0);
  const Eigen::Vector3d lo(point.x() - reach, point.y() - reach,
                           std::max(point.z() - options.tolerance - res, z0));
  const Eigen::Vector3d hi(point.x() + reach, point.y() + reach,
                           std::min(point.z() + options.tolerance + options.clearance + res,
                                    z1 + options.clearance + res));
  if (lo.z() > z1 || hi.z() < z0) {
    invalidStart("start " + pointText(point) + " has no surface within " +
                 std::to_string(options.tolerance) + " m (the map spans z " + std::to_string(z0) +
                 " to " + std::to_string(z1) + ")");
  }
  octomap::OcTreeKey klo, khi;
  if (!tree.coordToKeyChecked(lo.x(), lo.y(), lo.z(), klo) ||
      !tree.coordToKeyChecked(hi.x(), hi.y(), hi.z(), khi)) {
    invalidStart("start " + pointText(point) + " is outside the octree's range");
  }
  const int nx = khi[0] - klo[0] + 1, ny = khi[1] - klo[1] + 1, nz = khi[2] - klo[2] + 1;
  std::vector<char> occupied(static_cast<std::size_t>(nx) * ny * nz, 0);
  auto cell = [&](int i, int j, int k) -> char& {
    return occupied[(static_cast<std::size_t>(k) * ny + j) * nx + i];
  };
  const unsigned max_depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs_bbx(klo, khi), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const octomap::OcTreeKey base = it.getIndexKey();
    const int cells = 1 << (max_depth - it.getDepth());
    int a[3], b[3];
    for (int d = 0; d < 3; ++d) {
      a[d] = std::max<int>(base[d], klo[d]) - klo[d];
      b[d] = std::min<int>(base[d] + cells - 1, khi[d]) - klo[d];
    }
    for (int k = a[2]; k <= b[2]; ++k)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int i = a[0]; i <= b[0]; ++i)
          cell(i, j, k) = 1;
  }
  // Surface tops per column of the disc.
  const int clear_cells = static_cast<int>(std::ceil(options.clearance / res - 1e-9));
  struct Top {
    double z;
  };
  std::vector<Top> tops;
  const octomap::OcTreeKey own = tree.coordToKey(point.x(), point.y(), point.z());
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double cx = tree.keyToCoord(static_cast<octomap::key_type>(klo[0] + i));
      const double cy = tree.keyToCoord(static_cast<octomap::key_type>(klo[1] + j));
      const bool own_column = klo[0] + i == own[0] && klo[1] + j == own[1];
      if (!own_column && std::hypot(cx - point.x(), cy - point.y()) > reach) continue;
      int free_above = clear_cells;  // the block's top lies the clearance above any admissible top
      for (int k = nz - 1; k >= 0; --k) {
        if (!cell(i, j, k)) {
          ++free_above;
          continue;
        }
        const double top = tree.keyToCoord(static_cast<octomap::key_type>(klo[2] + k)) + 0.5 * res;
        if (free_above >= clear_cells && std::abs(top - point.z()) <= options.tolerance) {
          tops.push_back({top});
        }
        free_above = 0;
      }
    }
  }
  if (tops.empty()) {
    std::ostringstream os;
    os.precision(3);
    os << "start " << pointText(point) << " has no surface within " << options.tolerance
       << " m of its height";
    invalidStart(os.str());
  }
  double level = tops.front().z;
  for (const Top& t : tops) {
    if (std::abs(t.z - point.z()) < std::abs(level - point.z())) level = t.z;
  }
  double placed = level;
  for (const Top& t : tops) {
    if (std::abs(t.z - level) <= options.max_step) placed = std::max(placed, t.z);
  }
  PlacedPoint out;
  out.position = Eigen::Vector3d(point.x(), point.y(), placed);
  out.moved = placed - point.z();
  return out;
}

}  // namespace tracked_planner::terrain
