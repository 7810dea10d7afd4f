#include "tracked_planner/traversability/occupancy_columns.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "tracked_planner/common/status.h"

namespace tracked_planner::traversability {
namespace {

struct VoxelKey {
  uint16_t x, y, z;
};

constexpr size_t kMaxColumns = size_t{1} << 26;

}  // namespace

OccupancyColumns OccupancyColumns::fromOctree(const octomap::OcTree& tree) {
  OccupancyColumns c;
  c.resolution_ = tree.getResolution();
  const unsigned tree_depth = tree.getTreeDepth();

  // Pass over the leaves once, expanding pruned nodes to finest voxels.
  std::vector<VoxelKey> keys;
  keys.reserve(tree.size());
  int min_x = std::numeric_limits<int>::max(), max_x = -1;
  int min_y = std::numeric_limits<int>::max(), max_y = -1;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const octomap::OcTreeKey base = it.getIndexKey();
    const int side = 1 << (tree_depth - it.getDepth());
    min_x = std::min<int>(min_x, base[0]);
    max_x = std::max<int>(max_x, base[0] + side - 1);
    min_y = std::min<int>(min_y, base[1]);
    max_y = std::max<int>(max_y, base[1] + side - 1);
    for (int dx = 0; dx < side; ++dx) {
      for (int dy = 0; dy < side; ++dy) {
        for (int dz = 0; dz < side; ++dz) {
          keys.push_back({static_cast<uint16_t>(base[0] + dx), static_cast<uint16_t>(base[1] + dy),
                          static_cast<uint16_t>(base[2] + dz)});
        }
      }
    }
  }
  if (keys.empty()) throw Error(Status::kInvalidInput, "map has no occupied voxels");

  c.nx_ = max_x - min_x + 1;
  c.ny_ = max_y - min_y + 1;
  if (c.numColumns() > kMaxColumns) {
    std::ostringstream os;
    os << "map extent " << c.nx_ * c.resolution_ << " x " << c.ny_ * c.resolution_ << " m at "
       << c.resolution_ << " m needs too many columns for the traversability grid";
    throw Error(Status::kInvalidInput, os.str());
  }
  c.kx0_ = min_x;
  c.ky0_ = min_y;
  c.kz0_ = 0;
  octomap::OcTreeKey k0(static_cast<uint16_t>(min_x), static_cast<uint16_t>(min_y), 0);
  const octomap::point3d p0 = tree.keyToCoord(k0);
  c.x0_ = p0.x();
  c.y0_ = p0.y();
  c.z0_ = tree.keyToCoord(octomap::key_type{0});
  c.num_voxels_ = keys.size();

  // Counting sort by column, then sort heights inside each (short) column.
  const size_t ncols = c.numColumns();
  std::vector<uint32_t> begin(ncols + 1, 0);
  for (const auto& k : keys)
    ++begin[c.index(k.x - min_x, k.y - min_y) + 1];
  for (size_t i = 0; i < ncols; ++i)
    begin[i + 1] += begin[i];
  std::vector<uint16_t> heights(keys.size());
  {
    std::vector<uint32_t> fill(begin.begin(), begin.end() - 1);
    for (const auto& k : keys)
      heights[fill[c.index(k.x - min_x, k.y - min_y)]++] = k.z;
  }
  keys.clear();
  keys.shrink_to_fit();

  c.run_begin_.assign(ncols + 1, 0);
  c.runs_.reserve(ncols);
  for (size_t col = 0; col < ncols; ++col) {
    auto first = heights.begin() + begin[col];
    auto last = heights.begin() + begin[col + 1];
    std::sort(first, last);
    last = std::unique(first, last);  // overlapping leaves cannot happen, but be safe
    for (auto it = first; it != last;) {
      OccupiedRun run{*it, *it};
      ++it;
      while (it != last && *it == run.hi + 1)
        run.hi = *it++;
      c.runs_.push_back(run);
    }
    c.run_begin_[col + 1] = static_cast<uint32_t>(c.runs_.size());
  }
  return c;
}

bool OccupancyColumns::columnOf(double x, double y, int* cx, int* cy) const {
  if (!std::isfinite(x) || !std::isfinite(y)) return false;
  const double fx = std::floor((x - x0_) / resolution_ + 0.5);
  const double fy = std::floor((y - y0_) / resolution_ + 0.5);
  if (fx < 0 || fy < 0 || fx >= nx_ || fy >= ny_) return false;
  *cx = static_cast<int>(fx);
  *cy = static_cast<int>(fy);
  return true;
}

int OccupancyColumns::countInBand(size_t column, double lo, double hi, int limit) const {
  // Voxel k overlaps (lo, hi) iff zTop(k) > lo and zBottom(k) < hi.
  const double k_lo = std::floor((lo - z0_ - 0.5 * resolution_) / resolution_) + 1.0;
  const double k_hi = std::ceil((hi - z0_ + 0.5 * resolution_) / resolution_) - 1.0;
  int count = 0;
  for (const OccupiedRun* r = runsBegin(column); r != runsEnd(column) && count < limit; ++r) {
    const double a = std::max<double>(r->lo, k_lo);
    const double b = std::min<double>(r->hi, k_hi);
    if (b >= a) count += static_cast<int>(b - a) + 1;
  }
  return std::min(count, limit);
}

octomap::OcTreeKey OccupancyColumns::key(int cx, int cy, uint16_t kz) const {
  return octomap::OcTreeKey(static_cast<uint16_t>(kx0_ + cx), static_cast<uint16_t>(ky0_ + cy), kz);
}

}  // namespace tracked_planner::traversability
