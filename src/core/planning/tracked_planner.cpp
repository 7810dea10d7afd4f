#include "tracked_planner/planning/tracked_planner.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleDirectedControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "tracked_planner/physics/simulation.h"
#include "tracked_planner/planning/candidate_ranker.h"
#include "tracked_planner/planning/contact_goal.h"
#include "tracked_planner/planning/heuristic_samplers.h"
#include "tracked_planner/planning/physics_propagator.h"
#include "tracked_planner/planning/physics_state_space.h"
#include "tracked_planner/planning/physics_validity_checker.h"
#include "tracked_planner/planning/plan_validation.h"
#include "tracked_planner/planning/planner_factory.h"
#include "tracked_planner/planning/replay_propagator.h"
#include "tracked_planner/planning/search_stop.h"

namespace tracked_planner::planning {
namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void requireFinite(const Eigen::VectorXd& v, Status status, const std::string& what) {
  if (!v.allFinite()) throw Error(status, what + " is not finite");
}

}  // namespace

TrackedPlanner::TrackedPlanner(std::shared_ptr<const octomap::OcTree> map,
                               physics::RobotConfig robot,
                               traversability::TraversabilitySettings traversability)
    : map_(std::move(map)), robot_(std::move(robot)), traversability_(std::move(traversability)) {
  if (!map_) throw Error(Status::kInvalidInput, "no map");
}

std::shared_ptr<const traversability::TraversabilityGraph> TrackedPlanner::graph() {
  std::lock_guard<std::mutex> lock(graph_mutex_);
  if (!graph_) graph_ = traversability::TraversabilityGraph::build(*map_, traversability_);
  return graph_;
}

PlanResult TrackedPlanner::plan(const PlanRequest& request, const PlanCallbacks& callbacks) {
  try {
    return planOrThrow(request, callbacks);
  } catch (const Error& e) {
    PlanResult result;
    result.status = e.status();
    result.message = e.what();
    result.seed = request.settings.seed;
    result.settings = request.settings;
    return result;
  } catch (const std::exception& e) {
    PlanResult result;
    result.status = Status::kError;
    result.message = std::string("internal error: ") + e.what();
    result.seed = request.settings.seed;
    result.settings = request.settings;
    return result;
  }
}

PlanResult TrackedPlanner::planOrThrow(const PlanRequest& request, const PlanCallbacks& callbacks) {
  const PlannerSettings& s = request.settings;
  validate(s);
  requireFinite(request.start, Status::kInvalidStart, "start");
  requireFinite(request.goal, Status::kInvalidGoal, "goal");
  if (request.goal_yaw && !std::isfinite(*request.goal_yaw)) {
    throw Error(Status::kInvalidGoal, "goal yaw is not finite");
  }
  PlanResult result;
  result.seed = s.seed;
  result.settings = s;

  // Every RNG OMPL creates from here on derives from this seed: same seed, same plan.
  // (OMPL complains when seeds were drawn before, but reseeds all the same: silenced.)
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(s.seed == 0 ? 1 : s.seed);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  auto heuristic =
      std::make_shared<const traversability::Heuristic>(graph(), request.goal, s.goal_radius);
  result.goal = heuristic->goal();
  result.goal_yaw = request.goal_yaw;
  // The graph of a large map takes seconds on its first plan: a cancel meanwhile counts.
  if (callbacks.cancel != nullptr && callbacks.cancel->load()) {
    throw Error(Status::kTimeout, "cancelled before the search started");
  }

  auto make_sim = [this, model = s.model] {
    return std::make_unique<physics::Simulation>(map_, robot_.vehicle, model, robot_.world);
  };
  physics::Simulation start_sim(map_, robot_.vehicle, s.model, robot_.world);
  start_sim.placeRobot(request.start[0], request.start[1], request.start[2], request.start[3]);
  const double ground_offset = robot_.vehicle.groundOffset();
  result.h_start = heuristic->h(contactPointOf(start_sim.chassisPose(), ground_offset));
  if (result.h_start == std::numeric_limits<double>::infinity()) {
    throw Error(Status::kUnreachableGoal,
                "the goal cannot be reached from the start on the terrain graph");
  }

  // --- OMPL problem over the physical state ---
  auto space = std::make_shared<PhysicsStateSpace>(
      start_sim.snapshotSize(), chassisBounds(*map_, s.map_margin), ground_offset);
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  {
    ob::RealVectorBounds b(2);
    b.setLow(-robot_.vehicle.track.max_speed);
    b.setHigh(robot_.vehicle.track.max_speed);
    cspace->setBounds(b);
  }
  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  auto pool = std::make_shared<SimulationPool>(make_sim);
  // One set of limits for the search and its validation (validatePlan below).
  const ValidationChecks checks = validationChecksFor(s);
  auto propagator = std::make_shared<PhysicsPropagator>(si.get(), space.get(), pool, checks.health);
  auto replay = std::make_shared<ReplayPropagator>(si.get(), propagator);
  si->setStatePropagator(replay);
  auto checker = std::make_shared<PhysicsValidityChecker>(si.get(), space.get(), checks.limits);
  si->setStateValidityChecker(checker);
  si->setPropagationStepSize(s.propagation_step);
  si->setMinMaxControlDuration(static_cast<unsigned>(s.min_control_steps),
                               static_cast<unsigned>(s.max_control_steps));

  auto stats = std::make_shared<SearchStats>();
  // Declared after `si` and before the planner, so it outlives the samplers that borrow it
  // and is gone before the space it allocated from.
  std::unique_ptr<CandidateRanker> ranker;
  if (s.use_heuristic) {
    auto workers = std::make_shared<WorkerPool>(s.workers);
    ranker = std::make_unique<CandidateRanker>(
        si.get(), space.get(), propagator.get(), replay.get(), heuristic, s.controls_per_step,
        static_cast<unsigned>(s.failure_backoff_steps), workers, stats);
    cspace->setControlSamplerAllocator([r = ranker.get()](const oc::ControlSpace* cs) {
      return std::make_shared<HeuristicControlSampler>(cs, r);
    });
    si->setDirectedControlSamplerAllocator([r = ranker.get()](const oc::SpaceInformation* info) {
      return std::make_shared<HeuristicDirectedControlSampler>(info, r);
    });
  } else {
    si->setDirectedControlSamplerAllocator(
        [k = s.controls_per_step](const oc::SpaceInformation* info) {
          return std::make_shared<oc::SimpleDirectedControlSampler>(info, static_cast<unsigned>(k));
        });
  }
  si->setup();

  ob::ScopedState<> start(space);
  start_sim.snapshot(PhysicsStateSpace::snapshot(start.get()));
  space->setFlags(start.get(), PhysicsPropagator::flagsOf(start_sim, checks.health));
  if (const std::string why = checker->whyInvalid(start.get()); !why.empty()) {
    throw Error(Status::kInvalidStart, "start state is invalid: " + why);
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start);
  auto goal =
      std::make_shared<ContactGoal>(si, space.get(), heuristic->goal(), s.goal_radius,
                                    request.goal_yaw, s.goal_yaw_tolerance_deg * M_PI / 180.0);
  pdef->setGoal(goal);
  ob::PlannerPtr planner = makePlanner(s.planner, si, s.planner_params);
  planner->setProblemDefinition(pdef);
  planner->setup();

  // --- Search ---
  // The cap counts the states the search holds: the space's live states past those held when
  // the search first asks (the start, the planner's and the samplers' scratch). Counting
  // expansions times the most states one expansion can add (as before) stopped OMPL's own
  // sampler at 200 000 propagations holding 13 000 states, long before the time limit.
  // Thread-safe (candidate workers evaluate it inside their propagations).
  constexpr std::size_t kUnset = std::numeric_limits<std::size_t>::max();
  std::atomic<std::size_t> scratch_states{kUnset};
  auto capped = [&] {
    const std::size_t live = space->liveStates();
    std::size_t scratch = scratch_states.load();
    // The first caller records its count; a loser of that race reads the winner's.
    if (scratch == kUnset && scratch_states.compare_exchange_strong(scratch, live)) scratch = live;
    return live > scratch && live - scratch >= s.max_tree_states;
  };
  const SearchStop stop(callbacks.cancel, s.time_limit, capped);
  propagator->setStop(&stop);
  const auto t0 = stop.start();
  auto last_report = t0;
  const ob::PlannerTerminationCondition ptc([&] {
    const auto now = Clock::now();
    if (callbacks.progress && now - last_report >= std::chrono::seconds(1)) {
      last_report = now;
      callbacks.progress({secondsSince(t0), stats->expansions.load(), propagator->propagations(),
                          stats->best_h.load()});
    }
    // A first exact solution ends the search when asked (SST would otherwise optimise on).
    if (s.stop_at_first_solution && goal->reached()) return true;
    return stop.check();
  });
  // A first report at the start of the search (feedback at once, and a time origin for
  // callers measuring the time limit).
  if (callbacks.progress) callbacks.progress({0.0, 0, 0, stats->best_h.load()});
  const ob::PlannerStatus status = planner->solve(ptc);
  propagator->setStop(nullptr);  // `stop` dies with this frame; the validation below simulates
  result.planning_time_s = secondsSince(t0);
  result.propagations = propagator->propagations();
  result.expansions = stats->expansions.load();
  result.simulated_time_s = static_cast<double>(propagator->physicsSteps()) * start_sim.stepTime();

  ob::PlannerData data(si);
  planner->getPlannerData(data);
  result.tree_states = data.numVertices();
  if (callbacks.record_motions) {
    std::vector<unsigned> children;
    for (unsigned i = 0; i < data.numVertices(); ++i) {
      const ob::State* from = data.getVertex(i).getState();
      data.getEdges(i, children);
      for (unsigned j : children) {
        const ob::State* to = data.getVertex(j).getState();
        result.motions.push_back({space->chassisPosition(from), space->chassisPosition(to),
                                  heuristic->h(space->contactPoint(to))});
      }
    }
  }

  // --- Result ---
  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
  const bool approximate = status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
  std::string validation_failure;
  if (exact || approximate) {
    const auto& path = *pdef->getSolutionPath()->as<oc::PathControl>();
    double t = 0.0;
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
      PathPoint p;
      p.t = t;
      p.pose = space->chassisPose(path.getState(i));
      if (i < path.getControlCount()) {
        const double* u = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
        p.left = u[0];
        p.right = u[1];
        p.duration = path.getControlDuration(i);
      }
      t += p.duration;
      result.path.push_back(p);
    }
    result.goal_distance_m = goal->distanceGoal(path.getState(path.getStateCount() - 1));
    const ValidationResult v =
        validatePlan(map_, robot_, s.model, request.start, result.path, heuristic->goal(),
                     s.goal_radius, s.propagation_step, checks);
    // The goal's own measure (heading included) on the re-simulation's final pose; it is below
    // the radius only when the position is within it and the heading within its tolerance. A
    // re-simulation that turned unhealthy on the way never validates, wherever it ended.
    result.validation_goal_distance_m = goal->distanceOf(v.trajectory.back());
    result.validated = v.failure.empty() && result.validation_goal_distance_m <= s.goal_radius;
    validation_failure = v.failure.empty()
                             ? std::string()
                             : "re-simulation stopped at t = " + std::to_string(v.failure_time_s) +
                                   " s: " + v.failure;
    result.trajectory = v.trajectory;
  }
  const std::string why_stopped = describe(stop.reason());
  if (exact) {
    result.status = Status::kExactSolution;
    result.message = "exact solution";
  } else if (approximate) {
    result.status = Status::kApproximateSolution;
    result.message = why_stopped + "; best motion ends " + std::to_string(result.goal_distance_m) +
                     " m from the goal";
  } else {
    result.status = Status::kTimeout;
    result.message = why_stopped + " without a solution";
  }
  if (!validation_failure.empty()) {
    result.message += "; not validated: " + validation_failure;
  } else if ((exact || approximate) && !result.validated) {
    result.message += "; re-simulation ends " + std::to_string(result.validation_goal_distance_m) +
                      " m from the goal";
  }
  return result;
}

}  // namespace tracked_planner::planning
