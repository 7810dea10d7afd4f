#include "tracked_planner/physics/loop_projection.h"

#include <algorithm>
#include <cmath>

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

void LoopProjection::factor(const std::vector<Link>& links, double h) {
  const size_t n = links.size();
  perp_.resize(n);
  diag_.resize(n);
  off_.resize(n);
  for (size_t i = 0; i < n; ++i)
    perp_[i] = Eigen::Vector2d(-std::sin(links[i].theta), std::cos(links[i].theta));
  const double h2 = h * h;
  // A link's share of a block: its translation (a I) and its turn about the hinge axis.
  const auto share = [&](size_t j) {
    return Eigen::Matrix2d(h2 * links[j].inv_inertia * perp_[j] * perp_[j].transpose());
  };
  // Hinge i (links i and i + 1) and its coupling to hinge i + 1 through link i + 1.
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    diag_[i] =
        Eigen::Matrix2d((links[i].inv_mass + links[j].inv_mass) * Eigen::Matrix2d::Identity() +
                        share(i) + share(j));
    off_[i] = share(j) - links[j].inv_mass * Eigen::Matrix2d::Identity();
  }
  // The coupling blocks are symmetric up to rounding: one matrix for both sides.
  matrix_.factor(diag_, off_, off_);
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
    matrix_.solve(&rhs_);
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
  matrix_.solve(&rhs_);
  applyJt(links, h, rhs_, &dq_);
  for (size_t j = 0; j < n; ++j)
    v[j] += dq_[j];
}

}  // namespace tracked_planner::physics
