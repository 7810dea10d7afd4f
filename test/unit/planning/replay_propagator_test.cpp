#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "propagation_fixture.h"
#include "tracked_planner/planning/replay_propagator.h"

namespace tracked_planner::planning {
namespace {
namespace ob = ompl::base;
namespace oc = ompl::control;

bool sameState(const test::PropagationFixture& f, const ob::State* a, const ob::State* b) {
  return std::memcmp(PhysicsStateSpace::snapshot(a), PhysicsStateSpace::snapshot(b),
                     sizeof(double) * f.space->getDimension()) == 0;
}

struct Recorded {
  test::PropagationFixture f;
  std::shared_ptr<ReplayPropagator> replay =
      std::make_shared<ReplayPropagator>(f.si.get(), f.propagator);
  ob::ScopedState<> source = f.start();
  oc::Control* control = f.si->allocControl();
  std::vector<ob::State*> motion;

  // Simulates 6 steps the way the candidate ranker does and records them.
  Recorded() {
    auto* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
    u[0] = 0.6;
    u[1] = 0.2;
    motion.resize(6);
    f.si->allocStates(motion);
    const ob::State* from = source.get();
    for (ob::State* s : motion) {
      f.propagator->propagate(from, control, 0.1, s);
      from = s;
    }
    replay->record(source.get(), control, motion, motion.size());
    f.si->setStatePropagator(replay);
  }
  ~Recorded() {
    replay->forget();
    f.si->freeStates(motion);
    f.si->freeControl(control);
  }
};

TEST(ReplayPropagator, ThePlannersOwnPropagationOfTheChosenMotionIsReplayed) {
  Recorded r;
  const std::size_t simulated = r.f.propagator->propagations();
  // What KPIECE1 does after the sampler's choice: propagate the same control step by step.
  std::vector<ob::State*> states(6);
  r.f.si->allocStates(states);
  EXPECT_EQ(6u, r.f.si->propagateWhileValid(r.source.get(), r.control, 6, states, false));
  for (std::size_t i = 0; i < states.size(); ++i)
    EXPECT_TRUE(sameState(r.f, states[i], r.motion[i])) << i;
  EXPECT_EQ(6u, r.replay->replayedSteps());
  EXPECT_EQ(simulated, r.f.propagator->propagations());  // nothing simulated twice
  r.f.si->freeStates(states);
}

TEST(ReplayPropagator, AnythingElseIsSimulated) {
  Recorded r;
  const std::size_t simulated = r.f.propagator->propagations();
  oc::Control* other = r.f.si->allocControl();
  auto* u = other->as<oc::RealVectorControlSpace::ControlType>()->values;
  u[0] = 0.6;
  u[1] = 0.3;
  ob::ScopedState<> replayed(r.f.space), direct(r.f.space);
  r.replay->propagate(r.source.get(), other, 0.1, replayed.get());
  r.f.propagator->propagate(r.source.get(), other, 0.1, direct.get());
  EXPECT_TRUE(sameState(r.f, replayed.get(), direct.get()));
  EXPECT_FALSE(sameState(r.f, replayed.get(), r.motion[0]));
  // Once off the record, even the recorded control is simulated (the cursor is spent).
  r.replay->propagate(r.source.get(), r.control, 0.1, replayed.get());
  EXPECT_TRUE(sameState(r.f, replayed.get(), r.motion[0]));
  EXPECT_EQ(0u, r.replay->replayedSteps());
  EXPECT_EQ(simulated + 3, r.f.propagator->propagations());
  // A different duration from the recorded source is a different motion too.
  r.replay->record(r.source.get(), r.control, r.motion, r.motion.size());
  r.replay->propagate(r.source.get(), r.control, 0.2, replayed.get());
  EXPECT_EQ(0u, r.replay->replayedSteps());
  EXPECT_TRUE(sameState(r.f, replayed.get(), r.motion[1]));
  r.f.si->freeControl(other);
}

}  // namespace
}  // namespace tracked_planner::planning
