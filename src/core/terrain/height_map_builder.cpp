#include "tracked_planner/terrain/height_map_builder.h"

#include <algorithm>
#include <cmath>

#include "tracked_planner/terrain/voxel_insert.h"

namespace tracked_planner::terrain {
namespace {

// Tolerance so that heights that are exact multiples of the resolution do not flicker.
constexpr double kEps = 1e-9;

// Voxel indices whose centres lie strictly inside (bottom, top).
int firstIndexAbove(double bottom, double res) {
  return static_cast<int>(std::floor(bottom / res - 0.5 + kEps)) + 1;
}
int lastIndexBelow(double top, double res) {
  return static_cast<int>(std::ceil(top / res - 0.5 - kEps)) - 1;
}

}  // namespace

HeightMapBuilder::HeightMapBuilder(double resolution, double x_min, double x_max, double y_min,
                                   double y_max, double thickness)
    : resolution_(resolution),
      thickness_(thickness),
      i0_(static_cast<int>(std::floor(x_min / resolution + kEps))),
      j0_(static_cast<int>(std::floor(y_min / resolution + kEps))),
      nx_(static_cast<int>(std::ceil(x_max / resolution - kEps)) - i0_),
      ny_(static_cast<int>(std::ceil(y_max / resolution - kEps)) - j0_),
      top_(static_cast<std::size_t>(std::max(nx_, 0)) * std::max(ny_, 0), 0.0) {}

void HeightMapBuilder::raise(const std::function<bool(double, double)>& inside,
                             const std::function<double(double, double)>& top_fn) {
  raise(inside, top_fn, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL);
}

void HeightMapBuilder::raise(const std::function<bool(double, double)>& inside,
                             const std::function<double(double, double)>& top_fn, double x0,
                             double x1, double y0, double y1) {
  // Grid index range of the centres in [lo, hi], clipped to the grid before any conversion
  // to int (bounds like 1e9 stand for "to the end of the world").
  // One column of margin on each side: `inside` decides, the range only has to contain it.
  auto range = [this](double lo, double hi, int first, int count) {
    const double a = std::max(std::ceil(lo / resolution_ - 0.5) - 1.0 - first, 0.0);
    const double b = std::min(std::floor(hi / resolution_ - 0.5) + 1.0 - first, count - 1.0);
    return std::make_pair(static_cast<int>(a), static_cast<int>(std::max(b, a - 1.0)));
  };
  const auto [i_first, i_last] = range(x0, x1, i0_, nx_);
  const auto [j_first, j_last] = range(y0, y1, j0_, ny_);
  for (int j = j_first; j <= j_last; ++j) {
    const double y = centre(j0_ + j);
    for (int i = i_first; i <= i_last; ++i) {
      const double x = centre(i0_ + i);
      if (inside(x, y)) top(i, j) = std::max(top(i, j), top_fn(x, y));
    }
  }
}

void HeightMapBuilder::raiseBox(double x0, double x1, double y0, double y1, double height) {
  raise([=](double x, double y) { return x >= x0 && x < x1 && y >= y0 && y < y1; },
        [=](double, double) { return height; }, x0, x1, y0, y1);
}

void HeightMapBuilder::lowerBox(double x0, double x1, double y0, double y1, double height) {
  for (int j = 0; j < ny_; ++j) {
    const double y = centre(j0_ + j);
    if (y < y0 || y >= y1) continue;
    for (int i = 0; i < nx_; ++i) {
      const double x = centre(i0_ + i);
      if (x >= x0 && x < x1) top(i, j) = std::min(top(i, j), height);
    }
  }
}

void HeightMapBuilder::addSlab(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  slabs_.emplace_back(min, max);
}

double HeightMapBuilder::topAt(double x, double y) const {
  const int i = static_cast<int>(std::floor(x / resolution_)) - i0_;
  const int j = static_cast<int>(std::floor(y / resolution_)) - j0_;
  double result = (i >= 0 && i < nx_ && j >= 0 && j < ny_) ? top(i, j) : 0.0;
  for (const auto& [lo, hi] : slabs_) {
    if (x >= lo.x() && x < hi.x() && y >= lo.y() && y < hi.y()) result = std::max(result, hi.z());
  }
  return result;
}

std::shared_ptr<octomap::OcTree> HeightMapBuilder::build() const {
  auto tree = std::make_shared<octomap::OcTree>(resolution_);
  const double max_log = tree->getClampingThresMaxLog();
  auto fill = [&](int i, int j, int k0, int k1) {
    for (int k = k0; k <= k1; ++k) {
      const octomap::OcTreeKey key = tree->coordToKey(centre(i), centre(j), centre(k));
      tree->setNodeValue(key, max_log, /*lazy_eval=*/true);
    }
  };
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      double lowest = top(i, j);
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int ni = i + di;
          const int nj = j + dj;
          if (ni >= 0 && ni < nx_ && nj >= 0 && nj < ny_) lowest = std::min(lowest, top(ni, nj));
        }
      }
      fill(i0_ + i, j0_ + j, firstIndexAbove(lowest - thickness_, resolution_),
           lastIndexBelow(top(i, j), resolution_));
    }
  }
  // Slabs are clipped to the grid, so "to the end of the world" may be given as 1e9.
  auto clip = [](double v, double lo, double hi) { return std::min(std::max(v, lo), hi); };
  const double x_lo = i0_ * resolution_, x_hi = (i0_ + nx_) * resolution_;
  const double y_lo = j0_ * resolution_, y_hi = (j0_ + ny_) * resolution_;
  for (const auto& [lo, hi] : slabs_) {
    const int i_first = firstIndexAbove(clip(lo.x(), x_lo, x_hi), resolution_);
    const int i_last = lastIndexBelow(clip(hi.x(), x_lo, x_hi), resolution_);
    const int j_first = firstIndexAbove(clip(lo.y(), y_lo, y_hi), resolution_);
    const int j_last = lastIndexBelow(clip(hi.y(), y_lo, y_hi), resolution_);
    for (int j = j_first; j <= j_last; ++j) {
      for (int i = i_first; i <= i_last; ++i) {
        fill(i, j, firstIndexAbove(lo.z(), resolution_), lastIndexBelow(hi.z(), resolution_));
      }
    }
  }
  finishInsertion(*tree);
  return tree;
}

}  // namespace tracked_planner::terrain
