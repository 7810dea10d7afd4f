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

std::vector<double> ControlLayout::flipperTargets(const double* u) const {
  if (flipperDimensions() == 0) return {};
  if (flipperDimensions() == 2) return {u[2], u[2], u[3], u[3]};
  return {u[2], u[3], u[4], u[5]};
}

void ControlLayout::apply(const double* u, physics::Simulation& sim) const {
  sim.setTrackSpeeds(u[0], u[1]);
  const std::vector<double> targets = flipperTargets(u);
  for (std::size_t f = 0; f < targets.size(); ++f)
    sim.setFlipperTarget(static_cast<int>(f), targets[f]);
}

}  // namespace tracked_planner::planning
