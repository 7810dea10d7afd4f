#include "tracked_planner/planning/control_layout.h"

namespace tracked_planner::planning {

ControlLayout::ControlLayout(const physics::VehicleParams& vehicle, FlipperControl control)
    : max_speed_(vehicle.track.max_speed) {
  if (vehicle.flipperCount() == 0 || control == FlipperControl::kFixed) return;
  // VehicleParams::flippers holds one entry per pair: [front, rear].
  const int per_pair = control == FlipperControl::kPairs ? 1 : 2;
  for (const physics::FlipperParams& pair : vehicle.flippers) {
    for (int i = 0; i < per_pair; ++i) {
      lower_.push_back(pair.lower);
      upper_.push_back(pair.upper);
    }
  }
}

ompl::base::RealVectorBounds ControlLayout::bounds() const {
  ompl::base::RealVectorBounds b(dimension());
  for (unsigned d = 0; d < 2; ++d) {
    b.setLow(d, -max_speed_);
    b.setHigh(d, max_speed_);
  }
  for (unsigned d = 0; d < flipperDimensions(); ++d) {
    b.setLow(2 + d, lower_[d]);
    b.setHigh(2 + d, upper_[d]);
  }
  return b;
}

unsigned ControlLayout::dimensionOf(unsigned flipper) const {
  return 2 + (flipperDimensions() == 2 ? flipper / 2 : flipper);
}

std::vector<double> ControlLayout::flipperTargets(const double* u) const {
  std::vector<double> targets;
  if (flipperDimensions() == 0) return targets;
  for (unsigned f = 0; f < 4; ++f)
    targets.push_back(u[dimensionOf(f)]);
  return targets;
}

// Runs every propagation step: no allocation.
void ControlLayout::apply(const double* u, physics::Simulation& sim) const {
  sim.setTrackSpeeds(u[0], u[1]);
  if (flipperDimensions() == 0) return;
  for (unsigned f = 0; f < 4; ++f)
    sim.setFlipperTarget(static_cast<int>(f), u[dimensionOf(f)]);
}

}  // namespace tracked_planner::planning
