#include <gtest/gtest.h>

#include <map>
#include <memory>

#include "propagation_fixture.h"
#include "tracked_planner/planning/candidate_ranker.h"
#include "tracked_planner/traversability/heuristic.h"

namespace tracked_planner::planning {
namespace {
namespace ob = ompl::base;
namespace oc = ompl::control;

constexpr unsigned kMinSteps = 2;
constexpr unsigned kMaxSteps = 20;
constexpr int kCalls = 200;

// A ranker over the fixture's two-track controls with the default candidates.
std::unique_ptr<CandidateRanker> makeRanker(
    const test::PropagationFixture& f,
    const std::shared_ptr<const traversability::Heuristic>& heuristic,
    const RankingSettings& settings) {
  CandidateControls candidates(
      f.si->getControlSpace()->as<oc::RealVectorControlSpace>()->getBounds(), 0,
      planning::CandidateSampling(), f.sim->snapshotFlipperTargets());
  return std::make_unique<CandidateRanker>(
      f.si.get(), f.space.get(), f.propagator.get(), nullptr, heuristic, std::move(candidates),
      settings, std::make_shared<WorkerPool>(1), std::make_shared<SearchStats>());
}

// Full speed ahead towards a map bound 0.6 m in front of the robot: every candidate is the same
// motion, only its duration (2-20 steps) differs, so its first invalid step is known.
struct ForwardToTheBound {
  test::PropagationFixture f{
      physics::ModelType::kSurface,
      Eigen::AlignedBox3d(Eigen::Vector3d(-3, -4, -1), Eigen::Vector3d(0.6, 4, 2))};
  ob::ScopedState<> start = f.start();
  std::shared_ptr<const traversability::Heuristic> heuristic;

  ForwardToTheBound() {
    ob::RealVectorBounds ahead(2);
    ahead.setLow(1.0);
    ahead.setHigh(1.0);
    f.si->getControlSpace()->as<oc::RealVectorControlSpace>()->setBounds(ahead);
    f.si->setMinMaxControlDuration(kMinSteps, kMaxSteps);
    heuristic = std::make_shared<const traversability::Heuristic>(
        traversability::TraversabilityGraph::build(*f.map, test::shippedTraversability()),
        Eigen::Vector3d(5.0, 0.0, 0.0), 0.5);
  }

  // Valid steps of the motion before its first invalid state.
  unsigned validSteps() {
    oc::Control* u = f.si->allocControl();
    u->as<oc::RealVectorControlSpace::ControlType>()->values[0] = 1.0;
    u->as<oc::RealVectorControlSpace::ControlType>()->values[1] = 1.0;
    ob::ScopedState<> from = start, to(f.space);
    unsigned valid = 0;
    for (; valid < 2 * kMaxSteps; ++valid) {
      f.propagator->propagate(from.get(), u, 0.1, to.get());
      if (!f.si->isValid(to.get())) break;
      from = to;
    }
    f.si->freeControl(u);
    return valid;
  }

  // How often each kept step count comes back from kCalls choices, one candidate each.
  std::map<unsigned, int> keptSteps(unsigned backoff) {
    RankingSettings settings;
    settings.k = 1;
    settings.failure_backoff = backoff;
    const auto ranker = makeRanker(f, heuristic, settings);
    oc::Control* u = f.si->allocControl();
    std::map<unsigned, int> counts;
    for (int i = 0; i < kCalls; ++i)
      ++counts[ranker->choose(start.get(), u, nullptr)];
    f.si->freeControl(u);
    return counts;
  }
};

TEST(CandidateRanker, ACandidateThatTurnsInvalidIsCutBackBeforeItsFailure) {
  ForwardToTheBound w;
  const unsigned failure = w.validSteps();  // 8 steps (0.8 s) on this robot
  ASSERT_GE(failure, 6u);
  ASSERT_LE(failure, 10u);
  // Durations are uniform in [2, 20]: those past the failure (over half of them, 105 or more
  // of 200 expected) are cut; the others come back whole, each duration 1/19 of the time
  // (about 11 of 200).
  const auto count = [](const std::map<unsigned, int>& c, unsigned steps) {
    return c.count(steps) ? c.at(steps) : 0;
  };

  // Without a back-off a cut candidate keeps every valid state, up to the bound.
  const std::map<unsigned, int> whole = w.keptSteps(0);
  EXPECT_LE(whole.rbegin()->first, failure);
  EXPECT_GE(count(whole, failure), 50);

  // With one, it stops that many steps earlier, and nothing closer to the failure is common.
  const unsigned backoff = 4;
  const std::map<unsigned, int> cut = w.keptSteps(backoff);
  EXPECT_LE(cut.rbegin()->first, failure);
  EXPECT_GE(count(cut, failure - backoff), 50);
  for (unsigned s = failure - backoff + 1; s <= failure; ++s)
    EXPECT_LE(count(cut, s), 30) << s << " steps";

  // A cut that leaves less than the minimum duration drops the candidate.
  const std::map<unsigned, int> dropped = w.keptSteps(failure - 1);
  EXPECT_GE(count(dropped, 0), 50);
  EXPECT_EQ(count(dropped, 1), 0);
}

// Eight candidates from rest on open ground, towards a goal 5 m ahead: the lazy ranking
// simulates a fraction of them and keeps most of the progress of simulating all eight.
TEST(CandidateRanker, LazyRankingSimulatesAFractionForMostOfTheProgress) {
  test::PropagationFixture f{
      physics::ModelType::kSurface,
      Eigen::AlignedBox3d(Eigen::Vector3d(-4, -4, -1), Eigen::Vector3d(4, 4, 2))};
  f.si->setMinMaxControlDuration(5, 20);
  const ob::ScopedState<> start = f.start();
  const auto heuristic = std::make_shared<const traversability::Heuristic>(
      traversability::TraversabilityGraph::build(*f.map, test::shippedTraversability()),
      Eigen::Vector3d(3.5, 0.0, 0.0), 0.5);
  struct Outcome {
    std::size_t propagations;
    double mean_h;
  };
  const auto run = [&](bool lazy) {
    RankingSettings settings;
    settings.k = 8;
    settings.lazy = lazy;
    settings.track_separation = 2.0 * f.robot.vehicle.track_y;
    const auto ranker = makeRanker(f, heuristic, settings);
    oc::Control* u = f.si->allocControl();
    ob::ScopedState<> end(f.space);
    const std::size_t before = f.propagator->propagations();
    double h_sum = 0.0;
    constexpr int kChoices = 40;
    for (int i = 0; i < kChoices; ++i) {
      EXPECT_GT(ranker->choose(start.get(), u, end.get()), 0u);
      h_sum += heuristic->h(f.space->contactPoint(end.get()));
    }
    f.si->freeControl(u);
    return Outcome{f.propagator->propagations() - before, h_sum / kChoices};
  };
  const Outcome all = run(false);
  const Outcome lazy = run(true);
  const double h_start = heuristic->h(f.space->contactPoint(start.get()));
  EXPECT_LT(all.mean_h, h_start - 0.3);
  EXPECT_LT(lazy.propagations, all.propagations / 3)
      << lazy.propagations << " of " << all.propagations;
  // Most of the progress that simulating every candidate makes: from rest each motion falls
  // behind its prediction while the tracks spin up, so the lazy choice is not always the best.
  EXPECT_GT(h_start - lazy.mean_h, 0.6 * (h_start - all.mean_h))
      << "all " << all.mean_h << ", lazy " << lazy.mean_h << ", start " << h_start;
}

// Candidates driving straight into a goal 1 m ahead end at their first state inside it (the
// search would test only their last state), and never run longer.
TEST(CandidateRanker, CandidatesEndAtTheirFirstStateInTheGoal) {
  test::PropagationFixture f;
  ob::RealVectorBounds ahead(2);
  ahead.setLow(1.0);
  ahead.setHigh(1.0);
  f.si->getControlSpace()->as<oc::RealVectorControlSpace>()->setBounds(ahead);
  f.si->setMinMaxControlDuration(kMinSteps, kMaxSteps);
  const ob::ScopedState<> start = f.start();
  const Eigen::Vector3d goal_point = f.space->contactPoint(start.get()) + Eigen::Vector3d(1, 0, 0);
  const ContactGoal goal(f.si, f.space.get(), goal_point, 0.5);
  const auto heuristic = std::make_shared<const traversability::Heuristic>(
      traversability::TraversabilityGraph::build(*f.map, test::shippedTraversability()), goal_point,
      0.5);

  // Steps of full speed ahead until the first state in the goal.
  oc::Control* u = f.si->allocControl();
  u->as<oc::RealVectorControlSpace::ControlType>()->values[0] = 1.0;
  u->as<oc::RealVectorControlSpace::ControlType>()->values[1] = 1.0;
  ob::ScopedState<> from = start, to(f.space);
  unsigned reach = 0;
  while (reach < kMaxSteps && !goal.contains(from.get())) {
    f.propagator->propagate(from.get(), u, 0.1, to.get());
    from = to;
    ++reach;
  }
  ASSERT_GT(reach, kMinSteps);
  ASSERT_LT(reach, kMaxSteps);

  RankingSettings settings;
  settings.k = 1;
  const auto ranker = makeRanker(f, heuristic, settings);
  ranker->setGoal(&goal);
  ob::ScopedState<> dest(f.space);
  int reached = 0;
  for (int i = 0; i < kCalls; ++i) {
    const unsigned steps = ranker->choose(start.get(), u, dest.get());
    EXPECT_LE(steps, reach);
    EXPECT_EQ(goal.contains(dest.get()), steps == reach) << steps;
    reached += steps == reach ? 1 : 0;
  }
  EXPECT_GT(reached, kCalls / 2);  // durations 2-20 drawn uniformly: most reach it
  EXPECT_FALSE(goal.reached());
  f.si->freeControl(u);
}

}  // namespace
}  // namespace tracked_planner::planning
