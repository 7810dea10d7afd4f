#include "tracked_planner/planning/tracked_planner.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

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
#include "tracked_planner/planning/control_layout.h"
#include "tracked_planner/planning/heuristic_samplers.h"
#include "tracked_planner/planning/physics_propagator.h"
#include "tracked_planner/planning/physics_state_space.h"
#include "tracked_planner/planning/physics_validity_checker.h"
#include "tracked_planner/planning/plan_validation.h"
#include "tracked_planner/planning/planner_factory.h"
#include "tracked_planner/planning/replay_propagator.h"
#include "tracked_planner/planning/search_stop.h"
#include "tracked_planner/terrain/surface_placement.h"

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

// Impossible settings and non-finite poses end the plan before any work.
void checkRequest(const PlanRequest& request) {
  validate(request.settings);
  requireFinite(request.start, Status::kInvalidStart, "start");
  requireFinite(request.goal, Status::kInvalidGoal, "goal");
  if (request.goal_yaw && !std::isfinite(*request.goal_yaw)) {
    throw Error(Status::kInvalidGoal, "goal yaw is not finite");
  }
}

// Every RNG OMPL creates from here on derives from this seed: same seed, same plan.
// (OMPL complains when seeds were drawn before, but reseeds all the same: silenced.)
void seedOmpl(std::uint32_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed == 0 ? 1 : seed);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

// The OMPL problem over the physical state and everything its samplers and propagator borrow.
// Members are destroyed in reverse order: the planner first, the space last.
struct Problem {
  std::shared_ptr<PhysicsStateSpace> space;
  std::shared_ptr<oc::RealVectorControlSpace> cspace;
  oc::SpaceInformationPtr si;
  ValidationChecks checks;  // one set of limits for the search and its validation
  std::shared_ptr<PhysicsPropagator> propagator;
  std::shared_ptr<ReplayPropagator> replay;
  std::shared_ptr<PhysicsValidityChecker> checker;
  std::shared_ptr<SearchStats> stats = std::make_shared<SearchStats>();
  // After `si` and before the planner, so it outlives the samplers that borrow it and is
  // gone before the space it allocated from.
  std::unique_ptr<CandidateRanker> ranker;
  std::unique_ptr<ob::ScopedState<>> start;
  ob::ProblemDefinitionPtr pdef;
  std::shared_ptr<ContactGoal> goal;
  ob::PlannerPtr planner;
};

// Control sampling: the heuristic's ranked candidates (k per expansion, on `workers` threads),
// or OMPL's own samplers (k tries per directed sample).
void setControlSamplers(Problem& p, const PlannerSettings& s, const ControlLayout& layout,
                        double track_separation, std::size_t flipper_targets_offset,
                        const std::shared_ptr<const traversability::Heuristic>& heuristic) {
  if (!s.use_heuristic) {
    p.si->setDirectedControlSamplerAllocator(
        [k = s.controls_per_step](const oc::SpaceInformation* info) {
          return std::make_shared<oc::SimpleDirectedControlSampler>(info, static_cast<unsigned>(k));
        });
    return;
  }
  auto workers = std::make_shared<WorkerPool>(s.workers);
  CandidateControls candidates(p.cspace->getBounds(), layout.flipperDimensions(), s.candidates,
                               flipper_targets_offset);
  RankingSettings ranking;
  ranking.k = s.controls_per_step;
  ranking.failure_backoff = static_cast<unsigned>(s.failure_backoff_steps);
  ranking.lazy = s.lazy_candidates;
  ranking.lazy_slack = s.lazy_slack;
  ranking.batch = s.candidate_batch;
  ranking.track_separation = track_separation;
  p.ranker = std::make_unique<CandidateRanker>(p.si.get(), p.space.get(), p.propagator.get(),
                                               p.replay.get(), heuristic, std::move(candidates),
                                               ranking, workers, p.stats);
  p.cspace->setControlSamplerAllocator([r = p.ranker.get()](const oc::ControlSpace* cs) {
    return std::make_shared<HeuristicControlSampler>(cs, r);
  });
  p.si->setDirectedControlSamplerAllocator([r = p.ranker.get()](const oc::SpaceInformation* info) {
    return std::make_shared<HeuristicDirectedControlSampler>(info, r);
  });
}

// The state space, propagation through the physics, validity, samplers, the start state
// (refused when invalid), the goal region and the planner.
Problem buildProblem(const std::shared_ptr<const octomap::OcTree>& map,
                     const physics::RobotConfig& robot, const PlanRequest& request,
                     const std::shared_ptr<const traversability::Heuristic>& heuristic,
                     const std::shared_ptr<SimulationPool>& pool,
                     const physics::Simulation& start_sim) {
  const PlannerSettings& s = request.settings;
  Problem p;
  p.space = std::make_shared<PhysicsStateSpace>(
      start_sim.snapshotSize(), chassisBounds(*map, s.map_margin), robot.vehicle.groundOffset());
  const ControlLayout layout(robot.vehicle, s.flipper_control);
  p.cspace = std::make_shared<oc::RealVectorControlSpace>(p.space, layout.dimension());
  p.cspace->setBounds(layout.bounds());
  p.si = std::make_shared<oc::SpaceInformation>(p.space, p.cspace);

  p.checks = validationChecksFor(s);
  p.propagator =
      std::make_shared<PhysicsPropagator>(p.si.get(), p.space.get(), pool, layout, p.checks.health);
  p.replay = std::make_shared<ReplayPropagator>(p.si.get(), p.propagator);
  p.si->setStatePropagator(p.replay);
  p.checker = std::make_shared<PhysicsValidityChecker>(p.si.get(), p.space.get(), p.checks.limits);
  p.si->setStateValidityChecker(p.checker);
  p.si->setPropagationStepSize(s.propagation_step);
  p.si->setMinMaxControlDuration(static_cast<unsigned>(s.min_control_steps),
                                 static_cast<unsigned>(s.max_control_steps));
  setControlSamplers(p, s, layout, 2.0 * robot.vehicle.track_y, start_sim.snapshotFlipperTargets(),
                     heuristic);
  p.si->setup();

  p.start = std::make_unique<ob::ScopedState<>>(p.space);
  start_sim.snapshot(PhysicsStateSpace::snapshot(p.start->get()));
  p.space->setFlags(p.start->get(), PhysicsPropagator::flagsOf(start_sim, p.checks.health));
  if (const std::string why = p.checker->whyInvalid(p.start->get()); !why.empty()) {
    throw Error(Status::kInvalidStart, "start state is invalid: " + why);
  }
  p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
  p.pdef->addStartState(*p.start);
  p.goal = std::make_shared<ContactGoal>(p.si, p.space.get(), heuristic->goal(), s.goal_radius,
                                         request.goal_yaw, s.goal_yaw_tolerance_deg * M_PI / 180.0);
  // The heuristic guides where the tree grows as well as which control it takes.
  if (s.use_heuristic && s.progress_by_heuristic) p.goal->rankByHeuristic(heuristic);
  if (p.ranker) p.ranker->setGoal(p.goal.get());
  p.space->separateGoalInProjection(
      [goal = p.goal.get()](const ob::State* state) { return goal->contains(state); });
  p.pdef->setGoal(p.goal);
  p.planner = makePlanner(s.planner, p.si, s.planner_params);
  p.planner->setProblemDefinition(p.pdef);
  p.planner->setup();
  return p;
}

// The tree cap counts the states the search holds: the space's live states past those held
// when the search first asks (the start, the planner's and the samplers' scratch). Counting
// expansions times the most states one expansion can add (as before) stopped OMPL's own
// sampler at 200 000 propagations holding 13 000 states, long before the time limit.
// Thread-safe (candidate workers evaluate it inside their propagations).
std::function<bool()> treeCap(const PhysicsStateSpace& space, std::size_t max_tree_states) {
  constexpr std::size_t kUnset = std::numeric_limits<std::size_t>::max();
  auto scratch_states = std::make_shared<std::atomic<std::size_t>>(kUnset);
  return [&space, max_tree_states, scratch_states] {
    const std::size_t live = space.liveStates();
    std::size_t scratch = scratch_states->load();
    // The first caller records its count; a loser of that race reads the winner's.
    if (scratch == kUnset && scratch_states->compare_exchange_strong(scratch, live)) {
      scratch = live;
    }
    return live > scratch && live - scratch >= max_tree_states;
  };
}

// Runs the planner until a solution (when the settings stop at the first one) or the stop,
// reporting progress about once a second; fills the search statistics of `result`.
ob::PlannerStatus search(Problem& p, const SearchStop& stop, const PlannerSettings& s,
                         const PlanCallbacks& callbacks, double step_time, PlanResult* result) {
  p.propagator->setStop(&stop);
  const auto t0 = stop.start();
  auto last_report = t0;
  const ob::PlannerTerminationCondition ptc([&] {
    const auto now = Clock::now();
    if (callbacks.progress && now - last_report >= std::chrono::seconds(1)) {
      last_report = now;
      callbacks.progress({secondsSince(t0), p.stats->expansions.load(),
                          p.propagator->propagations(), p.stats->best_h.load()});
    }
    // A first exact solution ends the search when asked (SST would otherwise optimise on).
    if (s.stop_at_first_solution && p.goal->reached()) return true;
    return stop.check();
  });
  // A first report at the start of the search (feedback at once, and a time origin for
  // callers measuring the time limit).
  if (callbacks.progress) callbacks.progress({0.0, 0, 0, p.stats->best_h.load()});
  const ob::PlannerStatus status = p.planner->solve(ptc);
  p.propagator->setStop(nullptr);  // the stop dies with the caller; the validation simulates
  result->planning_time_s = secondsSince(t0);
  result->propagations = p.propagator->propagations();
  result->expansions = p.stats->expansions.load();
  result->simulated_time_s = static_cast<double>(p.propagator->physicsSteps()) * step_time;
  return status;
}

// The tree's size and, when asked, its motions (chassis positions, h at the end) for display.
void collectTree(const Problem& p, const traversability::Heuristic& heuristic, bool record_motions,
                 PlanResult* result) {
  ob::PlannerData data(p.si);
  p.planner->getPlannerData(data);
  result->tree_states = data.numVertices();
  if (!record_motions) return;
  std::vector<unsigned> children;
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    const ob::State* from = data.getVertex(i).getState();
    data.getEdges(i, children);
    for (unsigned j : children) {
      const ob::State* to = data.getVertex(j).getState();
      result->motions.push_back({p.space->chassisPosition(from), p.space->chassisPosition(to),
                                 heuristic.h(p.space->contactPoint(to))});
    }
  }
}

// The solution path as timed chassis poses with the controls that leave them. Flipper angles
// are read from each state restored into `sim`; the targets commanded from a state are those the
// next state's snapshot holds (as clamped to the joint limits; under `fixed` control, the
// default posture), and the last state keeps its own.
std::vector<PathPoint> pathOf(const PhysicsStateSpace& space, const oc::PathControl& path,
                              physics::Simulation& sim) {
  std::vector<PathPoint> points;
  const bool flippers = sim.flipperCount() > 0;
  double t = 0.0;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    PathPoint p;
    p.t = t;
    p.pose = space.chassisPose(path.getState(i));
    if (i < path.getControlCount()) {
      const double* u = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
      p.left = u[0];
      p.right = u[1];
      p.duration = path.getControlDuration(i);
    }
    if (flippers) {
      sim.restore(PhysicsStateSpace::snapshot(path.getState(i)));
      p.flippers = sim.flipperAngles();
      const double* next =
          PhysicsStateSpace::snapshot(path.getState(std::min(i + 1, path.getStateCount() - 1)));
      const double* targets = next + sim.snapshotFlipperTargets();
      p.flipper_targets.assign(targets, targets + sim.flipperCount());
    }
    t += p.duration;
    points.push_back(p);
  }
  return points;
}

// The status and message from how the search ended and, for a solution, the path and its
// validation: the controls re-simulated from the start in a fresh world.
void collectResult(const Problem& p, ob::PlannerStatus status, StopReason stop_reason,
                   const std::shared_ptr<const octomap::OcTree>& map,
                   const physics::RobotConfig& robot, const PlanRequest& request,
                   const traversability::Heuristic& heuristic, physics::Simulation& scratch,
                   PlanResult* result) {
  const PlannerSettings& s = request.settings;
  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
  const bool approximate = status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
  std::string validation_failure;
  if (exact || approximate) {
    const auto& path = *p.pdef->getSolutionPath()->as<oc::PathControl>();
    result->path = pathOf(*p.space, path, scratch);
    result->goal_distance_m = p.goal->distanceGoal(path.getState(path.getStateCount() - 1));
    const ValidationResult v =
        validatePlan(map, robot, s.model, *result->start, result->path, heuristic.goal(),
                     s.goal_radius, s.propagation_step, p.checks);
    // The goal's own measure (heading included) on the re-simulation's final pose; it is below
    // the radius only when the position is within it and the heading within its tolerance. A
    // re-simulation that turned unhealthy on the way never validates, wherever it ended.
    result->validation_goal_distance_m = p.goal->distanceOf(v.trajectory.back());
    result->validated = v.failure.empty() && result->validation_goal_distance_m <= s.goal_radius;
    validation_failure = v.failure.empty()
                             ? std::string()
                             : "re-simulation stopped at t = " + std::to_string(v.failure_time_s) +
                                   " s: " + v.failure;
    result->trajectory = v.trajectory;
  }
  const std::string why_stopped = describe(stop_reason);
  if (exact) {
    result->status = Status::kExactSolution;
    result->message = "exact solution";
  } else if (approximate) {
    result->status = Status::kApproximateSolution;
    result->message = why_stopped + "; best motion ends " +
                      std::to_string(result->goal_distance_m) + " m from the goal";
  } else {
    result->status = Status::kTimeout;
    result->message = why_stopped + " without a solution";
  }
  if (!validation_failure.empty()) {
    result->message += "; not validated: " + validation_failure;
  } else if ((exact || approximate) && !result->validated) {
    result->message += "; re-simulation ends " +
                       std::to_string(result->validation_goal_distance_m) + " m from the goal";
  }
}

}  // namespace

TrackedPlanner::TrackedPlanner(std::shared_ptr<const octomap::OcTree> map,
                               physics::RobotConfig robot,
                               traversability::TraversabilitySettings traversability)
    : map_(std::move(map)),
      robot_(std::move(robot)),
      traversability_(traversability::withRobotLimits(std::move(traversability), robot_.limits)) {
  if (!map_) throw Error(Status::kInvalidInput, "no map");
}

std::shared_ptr<const traversability::TraversabilityGraph> TrackedPlanner::graph() {
  std::lock_guard<std::mutex> lock(graph_mutex_);
  if (!graph_) graph_ = traversability::TraversabilityGraph::build(*map_, traversability_);
  return graph_;
}

Eigen::Vector4d TrackedPlanner::placedStart(const Eigen::Vector4d& start) const {
  terrain::PlacementOptions options;
  options.tolerance = traversability_.start_snap_tolerance;
  options.max_step = traversability_.max_step;
  options.clearance = traversability_.min_clearance;
  const terrain::PlacedPoint placed = terrain::placeOnSurface(*map_, start.head<3>(), options);
  return Eigen::Vector4d(start[0], start[1], placed.position.z(), start[3]);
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
  checkRequest(request);
  PlanResult result;
  result.seed = s.seed;
  result.settings = s;
  seedOmpl(s.seed);

  auto heuristic =
      std::make_shared<const traversability::Heuristic>(graph(), request.goal, s.goal_radius);
  result.goal = heuristic->goal();
  result.goal_yaw = request.goal_yaw;
  // The graph of a large map takes seconds on its first plan: a cancel meanwhile counts.
  if (callbacks.cancel != nullptr && callbacks.cancel->load()) {
    throw Error(Status::kTimeout, "cancelled before the search started");
  }

  result.start = placedStart(request.start);
  // The world that places the start is the calling thread's world of the search: one world
  // (ODE bodies, the terrain's bounds walk) fewer to build inside the timed search.
  auto pool = std::make_shared<SimulationPool>([map = map_, &robot = robot_, model = s.model] {
    return std::make_unique<physics::Simulation>(map, robot.vehicle, model, robot.world);
  });
  physics::Simulation& start_sim = pool->forThisThread();
  const Eigen::Vector4d& start = *result.start;
  start_sim.placeRobot(start[0], start[1], start[2], start[3]);
  result.h_start =
      heuristic->h(contactPointOf(start_sim.chassisPose(), robot_.vehicle.groundOffset()));
  if (result.h_start == std::numeric_limits<double>::infinity()) {
    throw Error(Status::kUnreachableGoal,
                "the goal cannot be reached from the start on the terrain graph");
  }

  Problem problem = buildProblem(map_, robot_, request, heuristic, pool, start_sim);
  const SearchStop stop(callbacks.cancel, s.time_limit, treeCap(*problem.space, s.max_tree_states));
  const ob::PlannerStatus status =
      search(problem, stop, s, callbacks, start_sim.stepTime(), &result);
  collectTree(problem, *heuristic, callbacks.record_motions, &result);
  collectResult(problem, status, stop.reason(), map_, robot_, request, *heuristic, start_sim,
                &result);
  return result;
}

}  // namespace tracked_planner::planning
