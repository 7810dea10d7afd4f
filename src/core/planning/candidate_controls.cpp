#include "tracked_planner/planning/candidate_controls.h"

#include <algorithm>

namespace tracked_planner::planning {

CandidateControls::CandidateControls(const ompl::base::RealVectorBounds& bounds,
                                     unsigned flipper_dims, CandidateSampling sampling,
                                     std::size_t targets_offset)
    : bounds_(bounds),
      flipper_dims_(flipper_dims),
      sampling_(std::move(sampling)),
      targets_offset_(targets_offset) {}

void CandidateControls::draw(const double* source, double* u, ompl::RNG& rng) const {
  // A snapshot's header holds the commanded left and right speeds at [1] and [2].
  const bool keep_tracks = rng.uniform01() < sampling_.track_keep_probability;
  for (unsigned d = 0; d < 2; ++d) {
    u[d] = keep_tracks ? std::clamp(source[1 + d] + rng.gaussian(0.0, sampling_.track_noise),
                                    bounds_.low[d], bounds_.high[d])
                       : rng.uniformReal(bounds_.low[d], bounds_.high[d]);
  }
  if (flipper_dims_ == 0) return;
  if (sampling_.uniform_flippers || sampling_.postures.empty()) {
    for (unsigned d = 2; d < 2 + flipper_dims_; ++d)
      u[d] = rng.uniformReal(bounds_.low[d], bounds_.high[d]);
    return;
  }
  // Flipper dimension d of 2 is pair d; of 4, flipper d ([fl, fr, rl, rr]).
  const double* held = source + targets_offset_;
  const bool keep = rng.uniform01() < sampling_.flipper_keep_probability;
  const std::size_t posture =
      static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(sampling_.postures.size()) - 1));
  for (unsigned d = 0; d < flipper_dims_; ++d) {
    const unsigned flipper = flipper_dims_ == 2 ? 2 * d : d;
    const double value = keep ? held[flipper]
                              : sampling_.postures[posture][flipper / 2] +
                                    rng.gaussian(0.0, sampling_.posture_noise);
    u[2 + d] = std::clamp(value, bounds_.low[2 + d], bounds_.high[2 + d]);
  }
}

}  // namespace tracked_planner::planning
