#include "tracked_planner/planning/physics_propagator.h"

#include <algorithm>
#include <cmath>

#include <ompl/control/spaces/RealVectorControlSpace.h>

namespace tracked_planner::planning {

PhysicsPropagator::PhysicsPropagator(ompl::control::SpaceInformation* si,
                                     const PhysicsStateSpace* space,
                                     std::shared_ptr<SimulationPool> pool, ControlLayout layout,
                                     physics::HealthLimits limits)
    : ompl::control::StatePropagator(si),
      space_(space),
      pool_(std::move(pool)),
      layout_(layout),
      limits_(limits) {}

unsigned PhysicsPropagator::flagsOf(const physics::Simulation& sim,
                                    const physics::HealthLimits& limits) {
  const physics::Health h = sim.health(limits);
  unsigned flags = 0;
  if (h.non_finite) flags |= kFlagNonFinite;
  if (h.exploding) flags |= kFlagExploding;
  if (h.chassis_contact) flags |= kFlagChassisContact;
  if (h.planarBroken(limits) || h.hingeBroken(limits)) flags |= kFlagConstraint;
  return flags;
}

void PhysicsPropagator::propagate(const ompl::base::State* state,
                                  const ompl::control::Control* control, double duration,
                                  ompl::base::State* result) const {
  physics::Simulation& sim = pool_->forThisThread();
  const double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
  const double* in = PhysicsStateSpace::snapshot(state);
  // A broken state is never simulated: ODE asserts (aborts the process) when it normalises a
  // non-finite quaternion, and an exploding one only gets worse. The result is the state,
  // flagged, so the validity checker rejects it.
  const bool finite_in =
      std::all_of(in, in + space_->snapshotSize(), [](double v) { return std::isfinite(v); });
  unsigned broken = finite_in ? 0u : static_cast<unsigned>(kFlagNonFinite);
  if (finite_in) {
    sim.restore(in);
    broken = flagsOf(sim, limits_) & (kFlagNonFinite | kFlagExploding);
  }
  if (broken != 0) {
    si_->copyState(result, state);
    space_->setFlags(result, broken);
    ++propagations_;
    return;
  }
  layout_.apply(u, sim);
  const long steps = std::lround(duration / sim.stepTime());
  unsigned flags = 0;
  long done = 0;
  while (done < steps) {
    if (stop_ != nullptr && stop_->check()) {
      flags |= kFlagStopped;
      break;
    }
    sim.step();
    ++done;
    const unsigned f = flagsOf(sim, limits_);
    flags |= f & kFlagChassisContact;
    // A broken state ends the motion (the validity checker rejects it); a chain torn past its
    // bounds is as unusable as an exploded one.
    if (f & (kFlagNonFinite | kFlagExploding | kFlagConstraint)) {
      flags |= f;
      break;
    }
  }
  sim.snapshot(PhysicsStateSpace::snapshot(result));
  space_->setFlags(result, flags);
  ++propagations_;
  physics_steps_ += static_cast<std::size_t>(done);
}

}  // namespace tracked_planner::planning
