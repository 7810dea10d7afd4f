#pragma once

#include <ode/ode.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "tracked_planner/physics/row_solver.h"

namespace tracked_planner::physics {

/// @brief One contact of a step: ODE's contact description and the two bodies (b2 may be 0).
struct StepContact {
  dContact contact{};
  dBodyID b1 = nullptr, b2 = nullptr;
};

/// @brief Steps an ODE world's bodies with RowSolver instead of QuickStep: the chain loops'
/// hinges solved directly in every sweep, everything else by projected Gauss-Seidel.
///
/// The rows are those ODE would build (same ERP, CFM, motors, limits, contact softness, surface
/// layer, correcting-velocity cap and friction approximation), read from the joints through
/// ODE's public API, so the model is described once, by its ODE joints. A loop hinge keeps only
/// its two rows in the loop's plane: the planar joints already hold the links on that plane,
/// and the hinge's three other rows would repeat theirs. Handles fixed, hinge, hinge2 and
/// user-mode angular motor joints; joint feedback is filled as ODE fills it.
class WorldStepper {
 public:
  /// @brief One closed loop: its hinges in order (hinge i joins link i to link i + 1) and the
  /// body whose x-z plane the loop lies in.
  struct LoopSpec {
    dBodyID carrier = nullptr;
    std::vector<dJointID> hinges;
  };

  /// @brief Reads the joints attached to `bodies` (the world's bodies, in a fixed order) and
  /// records what ODE keeps private (fixed joints' relative poses, hinges' second axes) from
  /// the current pose. Throws Error (kInvalidInput) for a joint type it does not handle.
  WorldStepper(dWorldID world, const std::vector<dBodyID>& bodies, std::vector<LoopSpec> loops,
               int sweeps);

  /// @brief Advances every body by h under its joints and `contacts`; fills joint feedback and
  /// `contact_forces` (force on b1 per contact, N), and clears the force accumulators.
  void step(double h, const std::vector<StepContact>& contacts,
            std::vector<Eigen::Vector3d>* contact_forces);

  /// @brief Doubles saveWarmStart() writes: the last step's impulses are state (the next
  /// step starts from them), so a snapshot holds them for bitwise restores.
  size_t warmStartSize() const { return 1 + kWarmRowDoubles * warm_capacity_; }
  /// @brief Writes warmStartSize() doubles: a count, then per row its key (two exact 32-bit
  /// halves), impulse, and contact point and normal; unused slots are zero.
  void saveWarmStart(double* out) const;
  /// @brief Reads what saveWarmStart() wrote; the next step starts from those impulses.
  void restoreWarmStart(const double* in);
  /// @brief Forgets the last step's impulses: the next step starts its rows at zero.
  void clearWarmStart();

 private:
  struct Joint {
    dJointID id = nullptr;
    int type = 0;
    int b1 = -1, b2 = -1;
    Eigen::Vector3d rel_pos = Eigen::Vector3d::Zero();  ///< fixed: R1^T (p1 - p2); PR: offset
    Eigen::Quaterniond rel_rot = Eigen::Quaterniond::Identity();  ///< fixed: R2^T R1
    Eigen::Vector3d axis2 = Eigen::Vector3d::Zero();    ///< hinge, PR: the axis in body 2's frame
    Eigen::Vector3d anchor2 = Eigen::Vector3d::Zero();  ///< PR: body 2's anchor, its frame
    double s0 = 1.0, c0 = 0.0;                          ///< hinge2: the axes' built angle
    int loop = -1;                                      ///< loop hinges: their loop
  };

  int indexOf(dBodyID body) const;
  Eigen::Vector3d position(int b) const;
  RowSolver::Row& addRow(int owner, int b1, int b2);
  void addPointRows(int owner, const Joint& j, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                    const Eigen::Vector3d axes[3], const double k[3]);
  /// A limit-or-motor row as ODE's addLimot builds it, keyed by `slot` within its joint;
  /// `can_limit`: the joint's stops apply to this axis; `linear`: a slide along it.
  void addLimitMotor(int owner, const Joint& j, const Eigen::Vector3d& axis, double angle,
                     int param_base, int slot, bool can_limit, bool linear = false);
  void addJointRows(int owner);
  /// Rows of loop l; `owner`: the joints_ index of its first hinge, advanced past its last.
  void addLoopRows(int l, int* owner);
  void addContactRows(const StepContact& c, int index);
  /// `b` repeats `a` from the other side: frictionless, same point, opposite normal and target.
  static bool mirrors(const StepContact& a, const StepContact& b);

  dWorldID world_;
  std::vector<dBodyID> bodies_;
  std::unordered_map<dBodyID, int> index_;
  std::vector<LoopSpec> loops_;
  std::vector<Joint> joints_;
  /// joints_ index of the first loop hinge; the rest follow, loop-major.
  int first_loop_joint_ = 0;
  int sweeps_;
  double h_ = 0.0, fps_ = 0.0, erp_ = 0.0, cfm_ = 0.0;
  double surface_layer_ = 0.0, max_correcting_vel_ = 0.0;  ///< the world's, read per step
  RowSolver solver_;
  std::vector<int> owner_;       ///< per row: joint index, or -(contact index + 1)
  std::vector<uint64_t> key_;    ///< per row: what it is, the same from step to step
  std::vector<int> joint_rows_;  ///< rows added so far per joint
  std::unordered_map<uint64_t, int> pair_count_;  ///< contacts so far per body pair
  uint64_t contact_key_ = 0;
  int contact_row_ = 0;
  int last_contact_row_ = 0;  ///< the last contact's normal row
  struct Where {
    Eigen::Vector3d pos = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
  };
  struct Warm {
    uint64_t key = 0;
    double lambda = 0.0;
    Where where;
  };
  static constexpr size_t kWarmRowDoubles = 9;
  /// Warm-start rows kept per joint and per body (its contacts and planar rows): the
  /// flippered chain's 370 joints and 195 bodies use 1 450-1 850 rows of these 2 670; rows
  /// beyond them start cold.
  static constexpr size_t kWarmRowsPerJoint = 3, kWarmRowsPerBody = 8;
  void indexWarmStart();

  std::vector<Where> where_;  ///< per row: its contact's point and normal (contact rows)
  size_t warm_capacity_ = 0;  ///< rows whose impulses carry to the next step
  std::vector<Warm> warm_;    ///< last step's rows, in row order, at most warm_capacity_
  std::unordered_map<uint64_t, int> warm_index_;  ///< warm_ index per row key
  std::vector<Eigen::Matrix3d> rotation_;
};

}  // namespace tracked_planner::physics
