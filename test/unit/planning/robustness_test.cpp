// Faults and limits of a running search: a physics explosion mid-plan, the tree-state cap, and
// how fast a cancel or the time limit ends a plan (measured, not slept).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "planning_test_utils.h"
#include "tracked_planner/physics/simulation.h"
#include "tracked_planner/planning/control_layout.h"
#include "tracked_planner/planning/physics_propagator.h"
#include "tracked_planner/planning/physics_state_space.h"
#include "tracked_planner/planning/physics_validity_checker.h"
#include "tracked_planner/planning/planner_factory.h"
#include "tracked_planner/planning/scenarios.h"
#include "tracked_planner/planning/tracked_planner.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::planning {
namespace {
namespace ob = ompl::base;
namespace oc = ompl::control;
using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// Offset of the chassis linear velocity in a snapshot: position (3), quaternion (4), then it.
constexpr std::size_t kChassisVelocity = PhysicsStateSpace::kChassisPosition + 7;

// Every `period`-th propagation starts from a copy of its state with the chassis flung at
// `speed` m/s (NaN allowed): what a solver blow-up in the middle of a plan looks like to the
// planner. Everything else is the real propagator.
class ExplodingPropagator : public oc::StatePropagator {
 public:
  ExplodingPropagator(oc::SpaceInformation* si, std::shared_ptr<PhysicsPropagator> real, int period,
                      double speed)
      : oc::StatePropagator(si), real_(std::move(real)), period_(period), speed_(speed) {}

  void propagate(const ob::State* state, const oc::Control* control, double duration,
                 ob::State* result) const override {
    if (++calls_ % period_ != 0) return real_->propagate(state, control, duration, result);
    ob::State* copy = si_->allocState();
    si_->copyState(copy, state);
    double* v = PhysicsStateSpace::snapshot(copy) + kChassisVelocity;
    v[0] = speed_;
    v[2] = speed_;
    real_->propagate(copy, control, duration, result);
    si_->freeState(copy);
    ++injected_;
  }
  bool canPropagateBackward() const override { return false; }
  int injected() const { return injected_; }

 private:
  std::shared_ptr<PhysicsPropagator> real_;
  int period_;
  double speed_;
  mutable int calls_ = 0;
  mutable int injected_ = 0;
};

// The chassis within 0.4 m of (x, 0) on the ground.
class ReachX : public ob::GoalRegion {
 public:
  ReachX(const ob::SpaceInformationPtr& si, const PhysicsStateSpace* space, double x)
      : ob::GoalRegion(si), space_(space), x_(x) {
    setThreshold(0.4);
  }
  double distanceGoal(const ob::State* s) const override {
    const Eigen::Vector3d p = space_->chassisPosition(s);
    return std::hypot(p.x() - x_, p.y());
  }

 private:
  const PhysicsStateSpace* space_;
  double x_;
};

struct Search {
  physics::RobotConfig robot = test::shippedRobot();
  std::shared_ptr<octomap::OcTree> map = terrain::makeBuiltinWorld("flat", 0.05).tree;
  physics::Simulation sim{map, robot.vehicle, physics::ModelType::kSurface, robot.world};
  std::shared_ptr<PhysicsStateSpace> space;
  oc::SpaceInformationPtr si;
  std::shared_ptr<PhysicsPropagator> propagator;
  std::shared_ptr<PhysicsValidityChecker> checker;

  Search() {
    test::seedOmpl(1);
    sim.placeRobot(0.0, 0.0, 0.0, 0.0);
    space = std::make_shared<PhysicsStateSpace>(
        sim.snapshotSize(),
        Eigen::AlignedBox3d(Eigen::Vector3d(-3, -4, -1), Eigen::Vector3d(8, 4, 2)),
        robot.vehicle.groundOffset());
    const ControlLayout layout(robot.vehicle, FlipperControl::kPairs);
    auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, layout.dimension());
    cspace->setBounds(layout.bounds());
    si = std::make_shared<oc::SpaceInformation>(space, cspace);
    auto pool = std::make_shared<SimulationPool>([this] {
      return std::make_unique<physics::Simulation>(map, robot.vehicle, physics::ModelType::kSurface,
                                                   robot.world);
    });
    propagator = std::make_shared<PhysicsPropagator>(si.get(), space.get(), pool, layout);
    checker = std::make_shared<PhysicsValidityChecker>(si.get(), space.get(), ValidityLimits());
    si->setStatePropagator(propagator);
    si->setStateValidityChecker(checker);
    si->setPropagationStepSize(0.1);
    si->setMinMaxControlDuration(5, 20);
    si->setup();
  }

  ob::ScopedState<> start() {
    ob::ScopedState<> s(space);
    sim.snapshot(PhysicsStateSpace::snapshot(s.get()));
    space->setFlags(s.get(), 0);
    return s;
  }
};

TEST(PhysicsExplosion, TheStateIsRejectedAndTheWorldRecovers) {
  Search f;
  const auto s = f.start();
  oc::Control* u = f.si->allocControl();
  auto* v = u->as<oc::RealVectorControlSpace::ControlType>()->values;
  v[0] = v[1] = 0.5;
  ob::ScopedState<> before(f.space), after(f.space);
  f.propagator->propagate(s.get(), u, 0.5, before.get());
  for (const double speed : {1e6, std::numeric_limits<double>::quiet_NaN()}) {
    ob::ScopedState<> bad = s, out(f.space);
    PhysicsStateSpace::snapshot(bad.get())[kChassisVelocity] = speed;
    f.propagator->propagate(bad.get(), u, 0.5, out.get());
    EXPECT_NE(f.space->flags(out.get()) & (kFlagExploding | kFlagNonFinite), 0u) << speed;
    EXPECT_FALSE(f.si->isValid(out.get())) << speed;
    const std::string why = f.checker->whyInvalid(out.get());
    EXPECT_TRUE(why.find("exploded") != std::string::npos ||
                why.find("non-finite") != std::string::npos)
        << speed << ": " << why;
  }
  // The same thread's world simulates the good state exactly as before the explosions.
  f.propagator->propagate(s.get(), u, 0.5, after.get());
  for (std::size_t i = 0; i < f.space->getDimension(); ++i) {
    ASSERT_EQ(PhysicsStateSpace::snapshot(before.get())[i],
              PhysicsStateSpace::snapshot(after.get())[i])
        << i;
  }
  f.si->freeControl(u);
}

TEST(PhysicsExplosion, PlanningContinuesPastExplodedMotions) {
  Search f;
  test::seedOmpl(3);
  // One propagation step in 11: every motion of 11 steps or more is cut by an explosion.
  auto exploding = std::make_shared<ExplodingPropagator>(f.si.get(), f.propagator, 11, 1e6);
  f.si->setStatePropagator(exploding);
  auto pdef = std::make_shared<ob::ProblemDefinition>(f.si);
  pdef->addStartState(f.start());
  pdef->setGoal(std::make_shared<ReachX>(f.si, f.space.get(), 2.5));
  auto planner = makePlanner("kpiece", f.si, {});
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(30.0);
  std::cout << "exploded motions injected: " << exploding->injected() << std::endl;
  EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << status.asString();
  EXPECT_GE(exploding->injected(), 5);
  // No exploded state entered the tree.
  ob::PlannerData data(f.si);
  planner->getPlannerData(data);
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    EXPECT_EQ(f.space->flags(data.getVertex(i).getState()) & (kFlagExploding | kFlagNonFinite), 0u);
  }
}

PlanRequest stepRequest(const LoadedScenario& sc) {
  PlanRequest r;
  r.start = sc.scenario.start;
  r.goal = sc.scenario.goal;
  r.settings = test::shippedPlannerSettings();
  r.settings.goal_radius = sc.scenario.goal_radius;
  r.settings.seed = 7;
  return r;
}

TEST(TreeCap, StopsPlanningWithAStatusAndThePlannerStaysUsable) {
  const LoadedScenario sc = loadScenario("step");
  TrackedPlanner planner(sc.map, test::shippedRobot(), test::shippedTraversability());
  PlanRequest r = stepRequest(sc);
  // Below what any solution holds: KPIECE1 ends a motion at each of its 0.25 m cells, so a
  // path to the goal 4.5-5 m away is at least 18 states.
  r.settings.max_tree_states = 10;
  r.settings.time_limit = 30.0;
  const auto t0 = Clock::now();
  const PlanResult capped = planner.plan(r);
  EXPECT_TRUE(capped.status == Status::kApproximateSolution || capped.status == Status::kTimeout)
      << toString(capped.status) << ": " << capped.message;
  EXPECT_NE(capped.message.find("max_tree_states"), std::string::npos) << capped.message;
  // Checked between expansions: the last one may add up to max_control_steps states past it.
  EXPECT_GE(capped.tree_states, r.settings.max_tree_states);
  EXPECT_LE(capped.tree_states, r.settings.max_tree_states + r.settings.max_control_steps);
  EXPECT_LT(seconds(Clock::now() - t0), 20.0) << "the cap, not the time limit, ended it";
  // The same planner then plans again without the cap (a short hop: cheap).
  r.settings.max_tree_states = 200000;
  r.goal = Eigen::Vector3d(1.2, 0.0, 0.0);
  const PlanResult again = planner.plan(r);
  EXPECT_EQ(again.status, Status::kExactSolution) << again.message;
}

// Runs a plan that cannot finish soon (k = 256 candidates of up to 60 steps per expansion, so
// one expansion takes far longer than a second) and measures how long the plan takes to
// return after `stop_after` s of search, by cancel or by the time limit.
struct StopLatency {
  double latency_s = 0.0;
  PlanResult result;
};

StopLatency measureStop(bool cancel, double stop_after) {
  const LoadedScenario sc = loadScenario("step");
  TrackedPlanner planner(sc.map, test::shippedRobot(), test::shippedTraversability());
  PlanRequest r = stepRequest(sc);
  // 256 candidates of up to 6 s, each simulated: expansions long enough to stop in the middle.
  r.settings.controls_per_step = 256;
  r.settings.lazy_candidates = false;
  r.settings.max_control_steps = 60;
  r.settings.time_limit = cancel ? 600.0 : stop_after;
  std::atomic<bool> cancel_flag{false};
  std::atomic<bool> searching{false};
  std::atomic<double> search_start_s{0.0};  // steady clock, s
  PlanCallbacks callbacks;
  callbacks.cancel = &cancel_flag;
  callbacks.record_motions = false;
  callbacks.progress = [&](const PlanProgress& p) {
    // Called about once a second from the search: its start is now - elapsed.
    if (!searching) {
      search_start_s = seconds(Clock::now().time_since_epoch()) - p.elapsed_s;
      searching = true;
    }
  };
  StopLatency out;
  std::atomic<double> returned_s{0.0};
  std::thread planning([&] {
    out.result = planner.plan(r, callbacks);
    returned_s = seconds(Clock::now().time_since_epoch());
  });
  double stop_s = 0.0;
  if (cancel) {
    // Cancel from another thread in the middle of an expansion.
    while (!searching)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    while (seconds(Clock::now().time_since_epoch()) < search_start_s + stop_after) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    stop_s = seconds(Clock::now().time_since_epoch());
    cancel_flag = true;
  }
  planning.join();
  if (!cancel) {
    EXPECT_TRUE(searching) << "no progress report: the search ran less than a second";
    stop_s = search_start_s + stop_after;
  }
  out.latency_s = returned_s - stop_s;
  return out;
}

// A loaded 2-core CI machine runs several builds at once; 1 s is the contract, the figures
// printed are what this machine measured.
TEST(StopLatency, CancelReturnsThePartialResultWithinASecond) {
  const StopLatency m = measureStop(/*cancel=*/true, 2.5);
  std::cout << "cancel -> plan() returned: " << m.latency_s << " s (" << m.result.expansions
            << " expansions, " << m.result.propagations << " propagations)" << std::endl;
  EXPECT_LT(m.latency_s, 1.0);
  EXPECT_GE(m.latency_s, 0.0);
  EXPECT_TRUE(m.result.status == Status::kApproximateSolution ||
              m.result.status == Status::kTimeout)
      << m.result.message;
  EXPECT_EQ(m.result.message.rfind("cancelled", 0), 0u) << m.result.message;
}

TEST(StopLatency, TimeLimitReturnsWithinASecond) {
  const StopLatency m = measureStop(/*cancel=*/false, 2.5);
  std::cout << "time limit -> plan() returned: " << m.latency_s << " s after the limit ("
            << m.result.planning_time_s << " s searching)" << std::endl;
  EXPECT_LT(m.latency_s, 1.0);
  EXPECT_GE(m.result.planning_time_s, 2.5);
  EXPECT_TRUE(m.result.status == Status::kApproximateSolution ||
              m.result.status == Status::kTimeout)
      << m.result.message;
  EXPECT_EQ(m.result.message.rfind("time limit reached", 0), 0u) << m.result.message;
}

}  // namespace
}  // namespace tracked_planner::planning
