#pragma once

#include <vector>

#include <Eigen/Core>

#include "tracked_planner/physics/cyclic_block_tridiagonal.h"

namespace tracked_planner::physics {

/// @brief Post-stabilisation of one closed chain loop in its track plane (Cline & Pai 2003):
/// after the ODE step, the links are moved by dq = -M^-1 J^T (J M^-1 J^T)^-1 C so that every
/// hinge closes again, and optionally the velocities by dv = -M^-1 J^T (J M^-1 J^T)^-1 J v.
///
/// A link is (x, z, theta) in its carrier's plane: origin mid-chord on the pitch line, its
/// hinges at +/- half_pitch along (cos theta, sin theta). Hinge i joins link i's front anchor
/// to link i + 1's rear anchor (cyclic), two rows each. J M^-1 J^T is then a cyclic block
/// tridiagonal matrix of 2 x 2 blocks, factored directly (CyclicBlockTridiagonal), not
/// iterated.
class LoopProjection {
 public:
  /// @brief One link's in-plane pose and inverse mass and inertia (about the hinge axis).
  struct Link {
    double x = 0.0, z = 0.0, theta = 0.0;
    double inv_mass = 0.0, inv_inertia = 0.0;
  };

  /// @brief Largest hinge anchor separation of `links` (m).
  static double maxGap(const std::vector<Link>& links, double half_pitch);

  /// @brief Newton steps of the position projection until every hinge gap is below
  /// `tolerance` or `max_iterations` are done; returns the largest gap before.
  double projectPositions(std::vector<Link>* links, double half_pitch, int max_iterations,
                          double tolerance);

  /// @brief Removes the hinge-separating part of the in-plane velocities (vx, vz, theta rate),
  /// M-orthogonally, at the links' current poses.
  void projectVelocities(const std::vector<Link>& links, double half_pitch,
                         std::vector<Eigen::Vector3d>* velocities);

 private:
  /// Factors J M^-1 J^T at `links` (needs at least 3 links).
  void factor(const std::vector<Link>& links, double half_pitch);
  /// dq = M^-1 J^T lambda added to each link's (x, z, theta) increment.
  void applyJt(const std::vector<Link>& links, double half_pitch,
               const std::vector<Eigen::Vector2d>& lambda, std::vector<Eigen::Vector3d>* dq) const;

  // Scratch, kept to avoid allocations per step.
  std::vector<Eigen::Vector2d> perp_;        ///< (-sin theta, cos theta) per link
  std::vector<Eigen::Matrix2d> diag_, off_;  ///< blocks of J M^-1 J^T
  CyclicBlockTridiagonal matrix_;
  std::vector<Eigen::Vector2d> rhs_;
  std::vector<Eigen::Vector3d> dq_;
};

}  // namespace tracked_planner::physics
