#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "tracked_planner/physics/cyclic_block_tridiagonal.h"

namespace tracked_planner::physics {

/// @brief Projected Gauss-Seidel over constraint rows in impulse form, with closed chain loops
/// solved as blocks: each sweep solves every loop's hinge rows exactly (one
/// CyclicBlockTridiagonal solve), the other rows one by one around them.
///
/// A row asks J v = rhs - cfm lambda for its impulse lambda within [lo, hi] (or within
/// +/- mu lambda of its normal row for a friction row). Loop rows are bilateral, two per hinge,
/// consecutive hinges sharing a body (hinge i's second body is hinge i + 1's first).
class RowSolver {
 public:
  /// @brief One body's inverse mass and world inverse inertia, and the velocities solved for.
  struct Body {
    double inv_mass = 0.0;
    Eigen::Matrix3d inv_inertia = Eigen::Matrix3d::Zero();
    Eigen::Vector3d v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
  };

  /// @brief One constraint row between body b1 and body b2 (-1: the static world).
  struct Row {
    int b1 = -1, b2 = -1;
    Eigen::Vector3d l1 = Eigen::Vector3d::Zero(), a1 = Eigen::Vector3d::Zero();
    Eigen::Vector3d l2 = Eigen::Vector3d::Zero(), a2 = Eigen::Vector3d::Zero();
    double rhs = 0.0;  ///< target J v (m/s, rad/s)
    double cfm = 0.0;  ///< velocity per unit impulse (ODE's CFM / h)
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    int normal = -1;  ///< friction row: index of its normal row; bounds +/- mu lambda[normal]
    double mu = 0.0;
    double lambda = 0.0;  ///< the impulse (N s), the initial guess on entry
  };

  /// @brief A closed loop's hinge rows: 2 * hinges consecutive rows from `first_row`.
  struct Loop {
    int first_row = 0;
    int hinges = 0;
  };

  std::vector<Body> bodies;  ///< Velocities in: unconstrained; out: constrained.
  std::vector<Row> rows;     ///< The rows; lambda out: the impulses.
  std::vector<Loop> loops;   ///< Loops over rows (needs at least 3 hinges each).

  /// @brief Runs `sweeps` sweeps (alternately forward and backward over the free rows).
  void solve(int sweeps);

 private:
  struct Cache {
    Eigen::Vector3d ml1, ma1, ml2, ma2;  ///< M^-1 J^T per body
    double inv_k = 0.0;                  ///< 1 / (J M^-1 J^T + cfm)
  };
  void prepare();
  double velocity(const Row& r) const;
  void apply(const Row& r, const Cache& c, double d);
  void sweepRow(int i);
  void sweepLoop(int l);

  std::vector<Cache> cache_;
  std::vector<char> in_loop_;
  std::vector<CyclicBlockTridiagonal> loop_matrix_;
  std::vector<Eigen::Vector2d> residual_;
  std::vector<Eigen::Matrix2d> diag_, off_;
};

}  // namespace tracked_planner::physics
