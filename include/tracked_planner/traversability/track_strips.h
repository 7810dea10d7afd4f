#pragma once

#include <cstdint>
#include <vector>

#include "tracked_planner/traversability/column_offsets.h"

namespace tracked_planner::traversability {

/// @brief The footprint's two track strips in each of `bins` heading bins over half a turn:
/// the columns under the outer quarter of the width on either side, bucketed along the track.
///
/// A robot stands on its tracks, so what decides whether it can stand headed along a bin is
/// where each track finds ground, not how much ground the footprint holds: a track with
/// ground only ahead of (or only behind) the centre, or over a run longer than the robot
/// bridges, tips the robot into the hole on that side; sparse ground (every other column
/// missing) carries it.
class TrackStrips {
 public:
  /// @brief Strips of a `length` x `width` footprint on a grid of `resolution`, `bins` heading
  /// bins of pi / bins; offsets index into `offsets` (which must cover the footprint).
  TrackStrips(double length, double width, double resolution, int bins,
              const std::vector<ColumnOffset>& offsets);

  /// @brief Bit k set when headed along bin k a track lacks ground at or ahead of the centre,
  /// or at or behind it, or has a run without ground longer than `max_run` (m). `supported(i)`
  /// says whether the column at offsets[i] has ground; the bins' strips share columns, so it is
  /// asked more than once per offset (cache it if it is costly).
  template <typename Supported>
  std::uint8_t unsupportedHeadings(double max_run, Supported&& supported) const {
    std::uint8_t blocked = 0;
    for (size_t k = 0; k < strips_.size(); ++k) {
      for (const Strip& strip : strips_[k]) {
        bool front = false, rear = false;
        int run = 0, longest = 0;
        for (size_t b = 0; b < strip.buckets.size(); ++b) {
          if (strip.buckets[b].empty()) continue;  // no column there: says nothing
          bool ground = false;
          for (int i : strip.buckets[b]) {
            if (supported(i)) {
              ground = true;
              break;
            }
          }
          const int along = static_cast<int>(b) - centre_;
          if (ground) {
            front = front || along >= 0;
            rear = rear || along <= 0;
            run = 0;
          } else {
            longest = std::max(longest, ++run);
          }
        }
        if (!front || !rear || longest * resolution_ > max_run + 1e-9) {
          blocked |= static_cast<std::uint8_t>(1u << k);
          break;
        }
      }
    }
    return blocked;
  }

 private:
  struct Strip {
    std::vector<std::vector<int>> buckets;  // offset indices per position along the track
  };
  double resolution_;
  int centre_;                              // the bucket at the footprint's centre
  std::vector<std::vector<Strip>> strips_;  // per bin: left and right
};

}  // namespace tracked_planner::traversability
