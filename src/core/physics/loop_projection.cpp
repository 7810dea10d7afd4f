#include "tracked_planner/physics/loop_projection.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace tracked_planner::physics {
namespace {

// Hinge i's violation: link i's front anchor less link i + 1's rear anchor.
Eigen::Vector2d gap(const LoopProjection::Link& a, const LoopProjection::Link& b, double h) {
  return Eigen::Vector2d(a.x + h * std::cos(a.theta) - b.x + h * std::cos(b.theta),
                         a.z + h * std::sin(a.theta) - b.z + h * std::sin(b.theta));
}

}  // namespace

double LoopProjection::maxGap(const std::vector<Link>& links, double half_pitch) {
  const size_t n = links.size();
  double worst = 0.0;
  for (size_t i = 0; i < n; ++i)
    worst = std::max(worst, gap(links[i], links[(i + 1) % n], half_pitch).norm());
  return worst;
}

// Factored here rather than by CyclicBlockTridiagonal: the same block LDL^T, on blocks that are
// symmetric up to rounding, with the roundings the shipped chain's figures were measured with.
void LoopProjection::factor(const std::vector<Link>& links, double h) {
  const size_t n = links.size();
  perp_.resize(n);
  pivot_inv_.resize(n);
  sub_.resize(n);
  last_.resize(n);
  for (size_t i = 0; i < n; ++i)
    perp_[i] = Eigen::Vector2d(-std::sin(links[i].theta), std::cos(links[i].theta));
  const double h2 = h * h;
  // A link's share of a block: its translation (a I) and its turn about the hinge axis.
  const auto share = [&](size_t j) {
    return Eigen::Matrix2d(h2 * links[j].inv_inertia * perp_[j] * perp_[j].transpose());
  };
  // Diagonal block of hinge i (links i and i + 1) and its coupling to hinge i + 1 (through
  // link i + 1); both symmetric.
  const auto diag = [&](size_t i) {
    const size_t j = (i + 1) % n;
    return Eigen::Matrix2d((links[i].inv_mass + links[j].inv_mass) * Eigen::Matrix2d::Identity() +
                           share(i) + share(j));
  };
  const auto off = [&](size_t i) {
    const size_t j = (i + 1) % n;
    return Eigen::Matrix2d(share(j) - links[j].inv_mass * Eigen::Matrix2d::Identity());
  };
  pivot_inv_[0] = diag(0).inverse();
  for (size_t i = 0; i + 2 < n; ++i) {
    const Eigen::Matrix2d o = off(i);
    sub_[i] = o * pivot_inv_[i];
    pivot_inv_[i + 1] = (diag(i + 1) - sub_[i] * o).inverse();
  }
  // The last block row couples to hinge 0 (the loop closes) and fills in along the way.
  Eigen::Matrix2d schur = diag(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    Eigen::Matrix2d a = i == 0 ? off(n - 1) : Eigen::Matrix2d(-last_[i - 1] * off(i - 1));
    if (i + 2 == n) a += off(n - 2);
    last_[i] = a * pivot_inv_[i];
    schur -= last_[i] * a.transpose();
  }
  pivot_inv_[n - 1] = schur.inverse();
}

void LoopProjection::solve(std::vector<Eigen::Vector2d>* b) const {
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

void LoopProjection::applyJt(const std::vector<Link>& links, double h,
                             const std::vector<Eigen::Vector2d>& lambda,
                             std::vector<Eigen::Vector3d>* dq) const {
  const size_t n = links.size();
  dq->resize(n);
  for (size_t j = 0; j < n; ++j) {
    // Link j is hinge j's first body (+I, h perp) and hinge j - 1's second (-I, h perp).
    const Eigen::Vector2d& ahead = lambda[j];
    const Eigen::Vector2d& behind = lambda[(j + n - 1) % n];
    const Eigen::Vector2d lin = links[j].inv_mass * (ahead - behind);
    (*dq)[j] =
        Eigen::Vector3d(lin.x(), lin.y(), links[j].inv_inertia * h * perp_[j].dot(ahead + behind));
  }
}

double LoopProjection::projectPositions(std::vector<Link>* links_in, double h, int max_iterations,
                                        double tolerance) {
  std::vector<Link>& links = *links_in;
  const size_t n = links.size();
  const double before = maxGap(links, h);
  if (n < 3) return before;
  double worst = before;
  for (int it = 0; it < max_iterations && worst > tolerance; ++it) {
    factor(links, h);
    rhs_.resize(n);
    for (size_t i = 0; i < n; ++i)
      rhs_[i] = -gap(links[i], links[(i + 1) % n], h);
    solve(&rhs_);
    applyJt(links, h, rhs_, &dq_);
    for (size_t j = 0; j < n; ++j) {
      links[j].x += dq_[j].x();
      links[j].z += dq_[j].y();
      links[j].theta += dq_[j].z();
    }
    worst = maxGap(links, h);
  }
  return before;
}

void LoopProjection::projectVelocities(const std::vector<Link>& links, double h,
                                       std::vector<Eigen::Vector3d>* velocities) {
  std::vector<Eigen::Vector3d>& v = *velocities;
  const size_t n = links.size();
  if (n < 3) return;
  factor(links, h);
  rhs_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    // d/dt of the gap: the anchors' relative velocity.
    rhs_[i] = -(Eigen::Vector2d(v[i].x() - v[j].x(), v[i].y() - v[j].y()) +
                h * (perp_[i] * v[i].z() + perp_[j] * v[j].z()));
  }
  solve(&rhs_);
  applyJt(links, h, rhs_, &dq_);
  for (size_t j = 0; j < n; ++j)
    v[j] += dq_[j];
}

}  // namespace tracked_planner::physics
