#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tracked_planner/physics/vehicle_model.h"

namespace tracked_planner::planning {

/// @brief How the planner commands the flippers: `pairs` (one target for the front pair, one
/// for the rear pair), `independent` (four targets) or `fixed` (they hold the robot's default
/// posture; the two-track control space, the baseline).
enum class FlipperControl { kPairs, kIndependent, kFixed };

/// @brief Parses "pairs", "independent" or "fixed"; throws Error(kInvalidInput) otherwise.
FlipperControl flipperControlFromString(const std::string& name);
/// @brief The setting's name.
std::string toString(FlipperControl control);

/// @brief How the heuristic draws its candidate controls (OMPL's own sampler draws every
/// dimension uniformly).
struct CandidateSampling {
  /// Chance that a candidate keeps the source state's track command (plus `track_noise`):
  /// climbing needs a steady command for seconds (a staircase at 0.4 m/s or more), which
  /// uniform draws of two track speeds rarely repeat.
  double track_keep_probability = 0.5;
  double track_noise = 0.1;  ///< m/s of Gaussian noise on a kept track command
  /// Draw flipper targets uniformly over the joint range instead of from the postures.
  bool uniform_flippers = false;
  /// Postures [front, rear] (rad) a candidate starts from, each equally likely: the default
  /// posture, level (gaps, stair flights), front raised (approaching an edge), front pressed
  /// down (cresting) and rear raised (descending), as the open-loop climbs drive them.
  std::vector<std::array<double, 2>> postures{
      {0.6, 0.3}, {0.0, 0.0}, {0.6, 0.0}, {-0.6, 0.0}, {0.0, 0.6}};
  double posture_noise = 0.1;             ///< rad of Gaussian noise on a posture, per flipper
  double flipper_keep_probability = 0.5;  ///< chance that a candidate keeps the source's targets
};

/// @brief Planner parameters; `config/planner.yaml` mirrors them (section `planner:`).
struct PlannerSettings {
  std::string planner = "kpiece";  ///< kpiece, rrt, sst, est or pdst
  int controls_per_step = 16;      ///< k: candidates ranked by the heuristic per expansion
  /// Simulate the k candidates lazily, in the order of the h a kinematic prediction gives
  /// (MotionPredictor), stopping once the best simulated h is no worse than the next one's
  /// prediction (less `lazy_slack` of its predicted progress); false simulates all k.
  bool lazy_candidates = true;
  double lazy_slack = 0.3;    ///< in [0, 1]: 0 stops only when no prediction is better
  int candidate_batch = 1;    ///< lazy candidates simulated per round (on `workers` threads)
  bool use_heuristic = true;  ///< false: OMPL's own control samplers
  /// With the heuristic: planners measure progress by h (ContactGoal::rankByHeuristic), so
  /// KPIECE1 grows its tree where the terrain graph says the goal is nearest.
  bool progress_by_heuristic = true;
  physics::ModelType model = physics::ModelType::kSurface;
  FlipperControl flipper_control = FlipperControl::kPairs;  ///< ignored without flippers
  CandidateSampling candidates;                             ///< the heuristic's candidates
  double time_limit = 60.0;                                 ///< s of planning (wall clock)
  std::uint32_t seed = 1;                ///< seeds OMPL and our samplers; same seed, same plan
  double goal_radius = 0.5;              ///< m around the goal's ground-contact point
  double goal_yaw_tolerance_deg = 20.0;  ///< heading tolerance of a request with a goal yaw
  double propagation_step = 0.1;         ///< s of simulation per OMPL propagation step
  int min_control_steps = 5;             ///< shortest control, in propagation steps
  int max_control_steps = 20;            ///< longest control, in propagation steps
  /// A heuristic candidate that turns invalid keeps only its states up to this many propagation
  /// steps before the first invalid one: the last ones are already committed to the failure (a
  /// rollover under way cannot be stopped in one step), and the tree would only fail from them.
  int failure_backoff_steps = 10;
  int workers = 1;             ///< threads propagating the k candidates (1 or more)
  double max_roll_deg = 45.0;  ///< rollover limit for valid states
  double max_pitch_deg = 50.0;
  bool reject_chassis_contact = true;    ///< chassis touching the terrain invalidates a state
  double map_margin = 0.5;               ///< m the chassis may leave the map's x/y bounds
  std::size_t max_tree_states = 200000;  ///< stop growing the tree past this many states
  /// Return the first exact solution at once. SST otherwise keeps improving its path until
  /// the time limit (KPIECE1, RRT, EST and PDST stop at their first one anyway); a rescue
  /// robot wants a plan now, so set false only to let SST optimise.
  bool stop_at_first_solution = true;
  /// OMPL planner parameters by name (e.g. goal_bias), applied through the planner's
  /// ParamSet; unknown names are rejected.
  std::map<std::string, std::string> planner_params;
};

/// @brief Throws Error(kInvalidInput) naming the first field with an impossible value.
void validate(const PlannerSettings& settings);

/// @brief Reads the `planner:` section of a YAML file into settings (unknown keys rejected).
PlannerSettings loadPlannerSettings(const std::string& path);

}  // namespace tracked_planner::planning
