#pragma once

#include <cstddef>

#include <ompl/util/RandomNumbers.h>

#include <ompl/base/spaces/RealVectorBounds.h>

#include "tracked_planner/planning/planner_settings.h"

namespace tracked_planner::planning {

/// @brief Draws the heuristic's candidate controls per CandidateSampling: track speeds uniform
/// within the motor limit or the source's command kept, flipper targets from postures or the
/// source's kept. Keeping lets a motion that works (a steady climb with the flippers level on
/// a flight of stairs) persist over many expansions; a servo at 0.8 rad/s needs most of a short
/// control to change posture at all.
class CandidateControls {
 public:
  /// @brief Candidates within `bounds` (the control space's: track speeds, then
  /// `flipper_dims` flipper targets as ControlLayout orders them); `targets_offset` is where a
  /// snapshot keeps the flipper targets (Simulation::snapshotFlipperTargets()).
  CandidateControls(const ompl::base::RealVectorBounds& bounds, unsigned flipper_dims,
                    CandidateSampling sampling, std::size_t targets_offset);

  /// @brief Writes one candidate (2 + flipper_dims doubles) for a state whose snapshot is
  /// `source`, drawing from `rng`.
  void draw(const double* source, double* u, ompl::RNG& rng) const;

 private:
  ompl::base::RealVectorBounds bounds_;
  unsigned flipper_dims_;
  CandidateSampling sampling_;
  std::size_t targets_offset_;
};

}  // namespace tracked_planner::planning
