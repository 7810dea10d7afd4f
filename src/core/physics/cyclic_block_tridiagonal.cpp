#include "tracked_planner/physics/cyclic_block_tridiagonal.h"

#include <cassert>

#include <Eigen/LU>

namespace tracked_planner::physics {

void CyclicBlockTridiagonal::factor(const std::vector<Eigen::Matrix2d>& diag,
                                    const std::vector<Eigen::Matrix2d>& off) {
  lower_.resize(off.size());
  for (size_t i = 0; i < off.size(); ++i)
    lower_[i] = off[i].transpose();
  factor(diag, off, lower_);
}

void CyclicBlockTridiagonal::factor(const std::vector<Eigen::Matrix2d>& diag,
                                    const std::vector<Eigen::Matrix2d>& upper,
                                    const std::vector<Eigen::Matrix2d>& lower) {
  const size_t n = diag.size();
  assert(n >= 3 && upper.size() == n && lower.size() == n);
  pivot_inv_.resize(n);
  sub_.resize(n);
  last_.resize(n);
  pivot_inv_[0] = diag[0].inverse();
  for (size_t i = 0; i + 2 < n; ++i) {
    sub_[i] = lower[i] * pivot_inv_[i];
    pivot_inv_[i + 1] = (diag[i + 1] - sub_[i] * upper[i]).inverse();
  }
  // The last block row couples to block 0 (the loop closes) and fills in along the way.
  Eigen::Matrix2d schur = diag[n - 1];
  for (size_t i = 0; i + 1 < n; ++i) {
    Eigen::Matrix2d w = i == 0 ? upper[n - 1] : Eigen::Matrix2d(-last_[i - 1] * upper[i - 1]);
    if (i + 2 == n) w += lower[n - 2];
    last_[i] = w * pivot_inv_[i];
    schur -= last_[i] * w.transpose();
  }
  pivot_inv_[n - 1] = schur.inverse();
}

void CyclicBlockTridiagonal::solve(std::vector<Eigen::Vector2d>* b) const {
  std::vector<Eigen::Vector2d>& x = *b;
  const size_t n = x.size();
  for (size_t i = 1; i + 1 < n; ++i)
    x[i] -= sub_[i - 1] * x[i - 1];
  for (size_t i = 0; i + 1 < n; ++i)
    x[n - 1] -= last_[i] * x[i];
  for (size_t i = 0; i < n; ++i)
    x[i] = pivot_inv_[i] * x[i];
  x[n - 2] -= last_[n - 2].transpose() * x[n - 1];
  for (size_t i = n - 2; i-- > 0;)
    x[i] -= sub_[i].transpose() * x[i + 1] + last_[i].transpose() * x[n - 1];
}

}  // namespace tracked_planner::physics
