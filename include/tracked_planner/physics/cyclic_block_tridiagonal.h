#pragma once

#include <vector>

#include <Eigen/Core>

namespace tracked_planner::physics {

/// @brief Direct solver for a symmetric positive definite cyclic block-tridiagonal matrix of
/// 2 x 2 blocks: the J M^-1 J^T of a closed loop's hinges, each hinge coupled to its two
/// neighbours through the link they share.
///
/// Block LDL^T with the last block row filled in: O(N) to factor and to solve, exact where
/// Gauss-Seidel on a 40-link loop leaves its slow modes almost untouched.
class CyclicBlockTridiagonal {
 public:
  /// @brief Factors the matrix A with A(i, i) = diag[i] and A(i, i + 1 mod n) = off[i]
  /// (so A(i + 1, i) = off[i]^T); needs n >= 3.
  void factor(const std::vector<Eigen::Matrix2d>& diag, const std::vector<Eigen::Matrix2d>& off);

  /// @brief The same with A(i + 1 mod n, i) given as lower[i]: a caller whose blocks are
  /// symmetric up to rounding passes them as both (the factor then rounds as theirs did).
  void factor(const std::vector<Eigen::Matrix2d>& diag, const std::vector<Eigen::Matrix2d>& upper,
              const std::vector<Eigen::Matrix2d>& lower);

  /// @brief Solves A x = b in place with the last factorisation.
  void solve(std::vector<Eigen::Vector2d>* b) const;

 private:
  std::vector<Eigen::Matrix2d> pivot_inv_;  ///< D_i^-1
  std::vector<Eigen::Matrix2d> sub_;        ///< L(i + 1, i)
  std::vector<Eigen::Matrix2d> last_;       ///< L(n - 1, i)
  std::vector<Eigen::Matrix2d> lower_;      ///< scratch: the transposed upper blocks
};

}  // namespace tracked_planner::physics
