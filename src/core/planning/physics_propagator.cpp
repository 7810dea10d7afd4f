#include "tracked_planner/planning/physics_propagator.h"

#include <cmath>

#include <ompl/control/spaces/RealVectorControlSpace.h>

namespace tracked_planner::planning {

PhysicsPropagator::PhysicsPropagator(ompl::control::SpaceInformation* si,
                                     const PhysicsStateSpace* space,
                                     std::shared_ptr<SimulationPool> pool,
                                     physics::HealthLimits limits)
    : ompl::control::StatePropagator(si), space_(space), pool_(std::move(pool)), limits_(limits) {}

unsigned PhysicsPropagator::flagsOf(const physics::Simulation& sim,
                                    const physics::HealthLimits& limits) {
  const physics::Health h = sim.health(limits);
  unsigned flags = 0;
  if (h.non_finite) flags |= kFlagNonFinite;
  if (h.exploding) flags |= kFlagExploding;
  if (h.chassis_contact) flags |= kFlagChassisContact;
  return flags;
}

void PhysicsPropagator::propagate(const ompl::base::State* state,
                                  const ompl::control::Control* control, double duration,
                                  ompl::base::State* result) const {
  physics::Simulation& sim = pool_->forThisThread();
  const double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
  sim.restore(PhysicsStateSpace::snapshot(state));
  sim.setTrackSpeeds(u[0], u[1]);
  const long steps = std::lround(duration / sim.stepTime());
  unsigned flags = 0;
  for (long i = 0; i < steps; ++i) {
    sim.step();
    const unsigned f = flagsOf(sim, limits_);
    flags |= f & kFlagChassisContact;
    if (f & (kFlagNonFinite | kFlagExploding)) {
      flags |= f;
      break;
    }
  }
  sim.snapshot(PhysicsStateSpace::snapshot(result));
  space_->setFlags(result, flags);
  ++propagations_;
  physics_steps_ += static_cast<std::size_t>(std::max(steps, 0L));
}

}  // namespace tracked_planner::planning
