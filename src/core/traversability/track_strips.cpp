#include "tracked_planner/traversability/track_strips.h"

#include <algorithm>
#include <cmath>

namespace tracked_planner::traversability {

TrackStrips::TrackStrips(double length, double width, double resolution, int bins,
                         const std::vector<ColumnOffset>& offsets)
    : resolution_(resolution),
      centre_(static_cast<int>(std::floor(0.5 * length / resolution + 0.5))),
      strips_(static_cast<size_t>(bins)) {
  // The outer quarter of the width holds the track (and the flipper) on either side; at least
  // one column line wide on coarse grids.
  const double half_width = 0.5 * width;
  const double inner = std::max(half_width - std::max(0.25 * width, resolution), 0.0);
  const int half_buckets = centre_;
  for (int k = 0; k < bins; ++k) {
    const double c = std::cos(k * M_PI / bins), s = std::sin(k * M_PI / bins);
    std::vector<Strip>& sides = strips_[static_cast<size_t>(k)];
    sides.resize(2);
    for (Strip& strip : sides)
      strip.buckets.resize(static_cast<size_t>(2 * half_buckets + 1));
    for (size_t i = 0; i < offsets.size(); ++i) {
      const double ex = offsets[i].dx * resolution, ey = offsets[i].dy * resolution;
      const double along = c * ex + s * ey, lateral = -s * ex + c * ey;
      if (std::abs(along) > 0.5 * length + 1e-9 || std::abs(lateral) > half_width + 1e-9 ||
          std::abs(lateral) < inner - 1e-9) {
        continue;
      }
      const int b = std::clamp(static_cast<int>(std::lround(along / resolution)), -half_buckets,
                               half_buckets);
      sides[lateral > 0.0 ? 0 : 1].buckets[static_cast<size_t>(b + half_buckets)].push_back(
          static_cast<int>(i));
    }
  }
}

}  // namespace tracked_planner::traversability
