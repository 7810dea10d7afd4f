#pragma once

#include <atomic>
#include <functional>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <Eigen/Geometry>

#include "tracked_planner/physics/simulation.h"

namespace tracked_planner::planning {

/// @brief Validity facts the propagator records in a state, since they come from the step
/// that produced it (contacts) and cannot be recomputed from poses alone.
enum StateFlag : unsigned {
  kFlagNonFinite = 1u << 0,
  kFlagExploding = 1u << 1,
  kFlagChassisContact = 1u << 2,
  kFlagStopped = 1u << 3,     ///< the search stopped during this motion: not fully simulated
  kFlagConstraint = 1u << 4,  ///< a chain constraint error past HealthLimits (planar, hinge)
};

/// @brief OMPL state space holding the full physical state of the robot.
///
/// A state is the physics snapshot (physics::Simulation's layout; the chassis is body 0)
/// followed by one word of StateFlag bits. Distance, bounds, sampling and the KPIECE projection use
/// the chassis position only: the rest of the state is what the simulation needs to continue.
class PhysicsStateSpace : public ompl::base::RealVectorStateSpace {
 public:
  /// @brief A space for snapshots of `snapshot_size` doubles; `bounds` limits the chassis
  /// position, `ground_offset` is the height of base_link above the ground contact point.
  PhysicsStateSpace(std::size_t snapshot_size, const Eigen::AlignedBox3d& bounds,
                    double ground_offset);

  /// @brief Euclidean distance between chassis positions.
  double distance(const ompl::base::State* a, const ompl::base::State* b) const override;
  /// @brief Chassis position within the bounds.
  bool satisfiesBounds(const ompl::base::State* state) const override;
  /// @brief Physical states are never altered to fit bounds.
  void enforceBounds(ompl::base::State*) const override {}
  /// @brief Samples chassis positions in the bounds (RRT/SST targets).
  ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
  /// @brief The chassis-position projection with 0.25 m cells (see separateGoalInProjection).
  void registerProjections() override;

  /// @brief Whether a state is in the goal region.
  using GoalTest = std::function<bool(const ompl::base::State*)>;

  /// @brief Makes the default projection tell the states `in_goal` accepts from the rest (a
  /// fourth coordinate): KPIECE1 keeps a new motion only when it reaches a cell that is new or
  /// covered at most two thirds of the average (else 1 in 20), so it dropped most motions into
  /// a goal region whose cells the tree already covered, without testing them for the goal.
  /// Call before the planner's setup.
  void separateGoalInProjection(GoalTest in_goal);
  /// @brief RealVectorStateSpace's, counted (liveStates()).
  ompl::base::State* allocState() const override;
  /// @brief RealVectorStateSpace's, counted (liveStates()).
  void freeState(ompl::base::State* state) const override;
  /// @brief States of this space allocated and not yet freed (thread-safe): the planner's
  /// tree plus its samplers' scratch, i.e. what the search holds in memory.
  std::size_t liveStates() const { return live_states_.load(std::memory_order_relaxed); }

  /// @brief Doubles of the physics snapshot at the start of a state.
  std::size_t snapshotSize() const { return snapshot_size_; }
  /// @brief The snapshot part of a state.
  static double* snapshot(ompl::base::State* state);
  /// @brief The snapshot part of a state.
  static const double* snapshot(const ompl::base::State* state);
  /// @brief StateFlag bits of a state.
  unsigned flags(const ompl::base::State* state) const;
  /// @brief Stores StateFlag bits in a state.
  void setFlags(ompl::base::State* state, unsigned flags) const;

  /// @brief Chassis pose of a state.
  Eigen::Isometry3d chassisPose(const ompl::base::State* state) const;
  /// @brief Chassis position of a state.
  Eigen::Vector3d chassisPosition(const ompl::base::State* state) const;
  /// @brief The ground contact point under the chassis (where the heuristic is queried and
  /// the goal is measured).
  Eigen::Vector3d contactPoint(const ompl::base::State* state) const;

  /// @brief Height of base_link above the ground contact point.
  double groundOffset() const { return ground_offset_; }
  /// @brief Chassis position bounds.
  const Eigen::AlignedBox3d& chassisBounds() const { return bounds_; }

  /// @brief Offset of the chassis position in a snapshot.
  static constexpr std::size_t kChassisPosition = physics::Simulation::kSnapshotChassis;
  /// @brief Offset of the chassis quaternion (w, x, y, z) in a snapshot.
  static constexpr std::size_t kChassisQuaternion = kChassisPosition + 3;

 private:
  std::size_t snapshot_size_;
  Eigen::AlignedBox3d bounds_;
  double ground_offset_;
  mutable std::atomic<std::size_t> live_states_{0};
};

}  // namespace tracked_planner::planning
