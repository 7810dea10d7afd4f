#include "tracked_planner/terrain/map_conditioning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tracked_planner/common/status.h"
#include "tracked_planner/terrain/column_runs.h"
#include "tracked_planner/terrain/octree_edit.h"

namespace tracked_planner::terrain {
namespace {

// A top cell with at most one of its eight horizontal neighbours occupied and the nine cells
// above it empty: a return in the air (dust, vegetation, the robot's own returns) or a single
// noisy sample sticking one cell out of a floor.
bool isolatedTop(const ColumnRuns& columns, int x, int y, int z) {
  int lateral = 0;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      if (columns.occupied(x + dx, y + dy, z + 1)) return false;
      if ((dx != 0 || dy != 0) && columns.occupied(x + dx, y + dy, z) && ++lateral > 1) {
        return false;
      }
    }
  }
  return true;
}

// The median of the tops on this level (own top and the neighbours' tops within one cell of
// it) over the 3 x 3 columns around (x, y), or z itself with fewer than five of them. A floor
// whose noise straddles a voxel boundary has tops one cell up or down at random; the median
// puts them back on the floor while edges of two cells or more are out of its reach.
int medianTop(const ColumnRuns& columns, int x, int y, int z) {
  int tops[9];
  int n = 0;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (const auto& run : columns.runs(x + dx, y + dy)) {
        if (std::abs(run.second - z) <= 1) {
          tops[n++] = run.second;
          break;
        }
      }
    }
  }
  if (n < 5) return z;
  std::nth_element(tops, tops + n / 2, tops + n);
  return tops[n / 2];
}

}  // namespace

ConditioningReport conditionMap(octomap::OcTree& tree, const ConditioningSettings& settings) {
  if (!std::isfinite(settings.solid_depth) || settings.solid_depth < 0.0) {
    throw Error(Status::kInvalidInput, "solid_depth must be finite and >= 0");
  }
  ConditioningReport report;
  const ColumnRuns columns(tree);
  const int depth_cells =
      static_cast<int>(std::ceil(settings.solid_depth / tree.getResolution() - 1e-9));
  auto key = [](int x, int y, int z) {
    return octomap::OcTreeKey(static_cast<octomap::key_type>(x), static_cast<octomap::key_type>(y),
                              static_cast<octomap::key_type>(z));
  };
  // Decisions are taken on the map as it came, so the result does not depend on the order in
  // which columns are visited. Each column's new cells are compared with its old ones; a map
  // as the loaders make it (every leaf occupied at the clamping maximum) gets only the
  // difference, any other is rebuilt from the new cells (its values become the maximum).
  const bool rebuild = !columns.onlyFullyOccupied();
  std::vector<octomap::OcTreeKey> add, remove, cells;
  std::vector<int> new_z;  // this column's new cells, ascending
  for (int x = columns.x0(); x < columns.x0() + columns.sizeX(); ++x) {
    for (int y = columns.y0(); y < columns.y0() + columns.sizeY(); ++y) {
      const ColumnRuns::Span runs = columns.runs(x, y);
      if (runs.empty()) continue;
      new_z.clear();
      int below_top = std::numeric_limits<int>::min();  // top of the (new) run below
      for (std::size_t r = 0; r < runs.size(); ++r) {
        const auto [bottom, old_top] = runs[r];
        int top = old_top;
        if (settings.drop_isolated && isolatedTop(columns, x, y, top)) {
          ++report.dropped;
          if (top == bottom) continue;  // the run was that one cell
          --top;
        } else if (settings.smooth_tops) {
          const int median = medianTop(columns, x, y, top);
          // Raising must leave a free cell under the run above.
          if (median < top ||
              (median > top && (r + 1 == runs.size() || runs[r + 1].first > top + 2))) {
            ++report.moved;
            top = median;
          }
        }
        // Down to depth_cells below the top, not into the run below.
        const int low = std::max({std::min(bottom, top - depth_cells + 1), below_top + 1});
        for (int z = low; z <= top; ++z)
          new_z.push_back(z);
        below_top = top;
      }
      report.cells_after += new_z.size();
      if (rebuild) {
        for (const int z : new_z)
          cells.push_back(key(x, y, z));
      }
      // Both sorted: a merge gives the cells to add and those to remove.
      auto n = new_z.begin();
      for (const auto& [lo, hi] : runs) {
        for (int z = lo; z <= hi; ++z) {
          while (n != new_z.end() && *n < z)
            add.push_back(key(x, y, *n++));
          if (n != new_z.end() && *n == z) {
            ++n;
          } else {
            remove.push_back(key(x, y, z));
          }
        }
      }
      for (; n != new_z.end(); ++n)
        add.push_back(key(x, y, *n));
    }
  }
  report.cells_before = columns.numCells();
  if (add.empty() && remove.empty()) return report;  // unchanged, values and all
  if (rebuild) {
    tree.clear();
    editCells(tree, cells, {});
  } else {
    editCells(tree, add, remove);
  }
  return report;
}

}  // namespace tracked_planner::terrain
