#pragma once

#include <vector>

#include <ompl/base/spaces/RealVectorBounds.h>

#include "tracked_planner/physics/simulation.h"
#include "tracked_planner/physics/vehicle_params.h"
#include "tracked_planner/planning/planner_settings.h"

namespace tracked_planner::planning {

/// @brief The meaning of one control vector: [left, right] track speeds (m/s), then the
/// flipper targets (rad) the FlipperControl asks for, [front, rear] or [fl, fr, rl, rr].
///
/// One place knows the layout, so the search, its validation and the outputs apply and read
/// controls alike. A robot without flippers always has the two-track layout.
class ControlLayout {
 public:
  /// @brief The layout for `vehicle` under `control`.
  ControlLayout(const physics::VehicleParams& vehicle, FlipperControl control);

  /// @brief Doubles per control.
  unsigned dimension() const { return 2 + flipperDimensions(); }
  /// @brief Control dimensions that are flipper targets (0, 2 or 4).
  unsigned flipperDimensions() const { return static_cast<unsigned>(lower_.size()); }
  /// @brief Track speeds within the motor limit, flipper targets within their joint limits.
  ompl::base::RealVectorBounds bounds() const;
  /// @brief Commands `u` (dimension() doubles) to the simulation.
  void apply(const double* u, physics::Simulation& sim) const;
  /// @brief The flipper targets [fl, fr, rl, rr] `u` commands; empty when the layout has none.
  std::vector<double> flipperTargets(const double* u) const;

 private:
  /// The control dimension holding flipper `flipper`'s target ([fl, fr, rl, rr]).
  unsigned dimensionOf(unsigned flipper) const;

  double max_speed_;
  std::vector<double> lower_;  ///< per flipper dimension (rad)
  std::vector<double> upper_;
};

}  // namespace tracked_planner::planning
