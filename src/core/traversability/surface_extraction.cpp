#include "tracked_planner/traversability/surface_extraction.h"

#include <cmath>
#include <limits>

#include "tracked_planner/common/status.h"

namespace tracked_planner::traversability {
namespace {

// Counts known-free voxels above kz in a column, up to `limit` voxels; stops at the first
// occupied or unknown voxel. Only used when unknown space is not free.
int knownFreeAbove(const octomap::OcTree& tree, const OccupancyColumns& columns, int cx, int cy,
                   uint16_t kz, int limit) {
  int n = 0;
  for (; n < limit && kz + 1 + n <= 0xFFFF; ++n) {
    const octomap::OcTreeNode* node =
        tree.search(columns.key(cx, cy, static_cast<uint16_t>(kz + 1 + n)));
    if (node == nullptr || tree.isNodeOccupied(node)) break;
  }
  return n;
}

}  // namespace

Surface extractSurface(const octomap::OcTree& tree, const OccupancyColumns& columns,
                       const TraversabilitySettings& settings) {
  const double res = columns.resolution();
  // Voxels of free space needed; a small epsilon keeps 0.5 m / 0.1 m at exactly 5.
  const int need = static_cast<int>(std::ceil(settings.min_clearance / res - 1e-6));
  const int preferred = static_cast<int>(std::ceil(settings.preferred_clearance / res - 1e-6));
  constexpr float kOpen = std::numeric_limits<float>::infinity();

  Surface s;
  const size_t ncols = columns.numColumns();
  s.column_begin.assign(ncols + 1, 0);
  s.points.reserve(ncols);
  for (int cx = 0; cx < columns.sizeX(); ++cx) {
    for (int cy = 0; cy < columns.sizeY(); ++cy) {
      const size_t col = columns.index(cx, cy);
      const OccupiedRun* first = columns.runsBegin(col);
      const OccupiedRun* last = columns.runsEnd(col);
      for (const OccupiedRun* r = first; r != last; ++r) {
        const bool top = (r + 1 == last);
        const int gap = top ? std::numeric_limits<int>::max() : (r + 1)->lo - r->hi - 1;
        float clearance = top ? kOpen : static_cast<float>(gap * res);
        if (!settings.unknown_is_free) {
          // Conservative: only known free space counts, up to what the costs can tell apart.
          const int probe = std::min(gap, preferred + 1);
          const int free = knownFreeAbove(tree, columns, cx, cy, r->hi, probe);
          if (free < probe) clearance = static_cast<float>(free * res);
        }
        if (clearance + 1e-6 < need * res) continue;
        const float x = static_cast<float>(columns.x(cx));
        const float y = static_cast<float>(columns.y(cy));
        s.points.emplace_back(x, y, static_cast<float>(columns.zTop(r->hi)));
        s.column.push_back(static_cast<uint32_t>(col));
        s.key_z.push_back(r->hi);
        s.clearance.push_back(clearance);
      }
      s.column_begin[col + 1] = static_cast<uint32_t>(s.points.size());
    }
  }
  if (s.points.empty()) {
    throw Error(Status::kInvalidInput, "map has no surface with the required clearance (" +
                                           std::to_string(settings.min_clearance) + " m)");
  }
  return s;
}

}  // namespace tracked_planner::traversability
