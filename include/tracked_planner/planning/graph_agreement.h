#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>
#include <Eigen/Core>

#include "tracked_planner/physics/robot_config.h"
#include "tracked_planner/physics/vehicle_model.h"
#include "tracked_planner/planning/plan_validation.h"
#include "tracked_planner/terrain/surface_placement.h"
#include "tracked_planner/traversability/heuristic.h"

namespace tracked_planner::planning {

/// @brief What the graph/physics agreement check samples and what counts as progress.
struct AgreementSettings {
  std::size_t samples = 100;    ///< vertices to try (fewer when fewer are eligible)
  std::uint64_t seed = 1;       ///< same seed, same vertices
  double drive_distance = 1.0;  ///< m the robot is commanded to drive (speed x time)
  double speed = 0.5;           ///< m/s on both tracks
  /// Fraction of drive_distance the ground contact must end further along the start heading
  /// (horizontally) for the drive to count as progress.
  double min_progress_fraction = 0.5;
  /// m of the descent path (towards lower cost-to-go) whose end sets the heading; it smooths
  /// the 16 grid directions of single edges.
  double heading_lookahead = 0.5;
  physics::ModelType model = physics::ModelType::kSurface;
  /// The planner's validity checks (roll, pitch, chassis contact, health, map bounds).
  ValidationChecks checks;
  double sample_period = 0.1;  ///< s between roll/pitch/bounds checks (the propagation step)
};

/// @brief Throws Error(kInvalidInput) naming the first bad value.
void validate(const AgreementSettings& settings);

/// @brief One sampled vertex that the physics did not agree with.
struct AgreementFailure {
  std::uint32_t vertex = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< the vertex's contact point
  double yaw = 0.0;                                    ///< heading it was driven along (rad)
  bool placed = false;      ///< false: placement failed; true: the drive failed
  std::string reason;       ///< why, in words
  double progress_m = 0.0;  ///< progress made before it failed (0 for placement failures)
};

/// @brief Outcome of checkGraphAgreement().
struct AgreementReport {
  std::size_t eligible = 0;      ///< traversable, reachable vertices with a descent path
  std::size_t samples = 0;       ///< vertices tried
  std::size_t placed = 0;        ///< placed as the planner places a start, and valid there
  std::size_t progressed = 0;    ///< placed, drove validly and made progress
  double mean_progress_m = 0.0;  ///< over the placed samples
  std::vector<AgreementFailure> failures;  ///< in sampling order

  /// @brief placed / samples (1 for no samples).
  double placedFraction() const;
  /// @brief progressed / samples: the agreement (1 for no samples).
  double progressedFraction() const;
};

/// @brief Samples traversable vertices of `heuristic`'s graph that can reach its goal, places
/// the robot at each (terrain::placeOnSurface with `placement`, then Simulation::placeRobot,
/// then the planner's start validity) heading along the cost-to-go gradient (towards the
/// point `heading_lookahead` down the descent path), drives both tracks at `speed` for
/// drive_distance / speed with the flippers at their default posture, checking validity as
/// the planner does, and counts those that end at least min_progress_fraction x
/// drive_distance further along the heading.
///
/// A vertex is eligible when its cost is finite, its label finite and its descent path at
/// least drive_distance long (so the goal region is not inside the drive). Sampling is a
/// seeded partial Fisher-Yates shuffle over the vertex ids (raw mt19937_64 output, the same
/// sample on every standard library). Throws Error(kInvalidInput) for bad settings or a null
/// map.
AgreementReport checkGraphAgreement(std::shared_ptr<const octomap::OcTree> map,
                                    const physics::RobotConfig& robot,
                                    const traversability::Heuristic& heuristic,
                                    const terrain::PlacementOptions& placement,
                                    const AgreementSettings& settings = {});

/// @brief The placement the planner uses for a graph built with `settings`
/// (TrackedPlanner::placedStart's options).
terrain::PlacementOptions plannerPlacement(const traversability::TraversabilitySettings& settings);

}  // namespace tracked_planner::planning
