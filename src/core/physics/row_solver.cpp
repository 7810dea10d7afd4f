#include "tracked_planner/physics/row_solver.h"

#include <algorithm>

namespace tracked_planner::physics {

double RowSolver::velocity(const Row& r) const {
  double v = 0.0;
  if (r.b1 >= 0) v += r.l1.dot(bodies[r.b1].v) + r.a1.dot(bodies[r.b1].w);
  if (r.b2 >= 0) v += r.l2.dot(bodies[r.b2].v) + r.a2.dot(bodies[r.b2].w);
  return v;
}

void RowSolver::apply(const Row& r, const Cache& c, double d) {
  if (r.b1 >= 0) {
    bodies[r.b1].v += d * c.ml1;
    bodies[r.b1].w += d * c.ma1;
  }
  if (r.b2 >= 0) {
    bodies[r.b2].v += d * c.ml2;
    bodies[r.b2].w += d * c.ma2;
  }
}

void RowSolver::prepare() {
  const size_t n = rows.size();
  cache_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Row& r = rows[i];
    Cache& c = cache_[i];
    double k = r.cfm;
    c.ml1.setZero();
    c.ma1.setZero();
    c.ml2.setZero();
    c.ma2.setZero();
    if (r.b1 >= 0) {
      c.ml1 = bodies[r.b1].inv_mass * r.l1;
      c.ma1 = bodies[r.b1].inv_inertia * r.a1;
      k += r.l1.dot(c.ml1) + r.a1.dot(c.ma1);
    }
    if (r.b2 >= 0) {
      c.ml2 = bodies[r.b2].inv_mass * r.l2;
      c.ma2 = bodies[r.b2].inv_inertia * r.a2;
      k += r.l2.dot(c.ml2) + r.a2.dot(c.ma2);
    }
    c.inv_k = k > 0.0 ? 1.0 / k : 0.0;
  }
  in_loop_.assign(n, 0);
  loop_matrix_.resize(loops.size());
  for (size_t l = 0; l < loops.size(); ++l) {
    const Loop& loop = loops[l];
    const int m = loop.hinges;
    diag_.resize(m);
    off_.resize(m);
    for (int h = 0; h < m; ++h) {
      const int r0 = loop.first_row + 2 * h;
      const int next = loop.first_row + 2 * ((h + 1) % m);
      for (int a = 0; a < 2; ++a) {
        in_loop_[r0 + a] = 1;
        const Row& ra = rows[r0 + a];
        for (int b = 0; b < 2; ++b) {
          // This hinge's rows with each other (both bodies), and with the next hinge's rows
          // through the body they share (this hinge's second, the next one's first).
          const Cache& cb = cache_[r0 + b];
          diag_[h](a, b) = ra.l1.dot(cb.ml1) + ra.a1.dot(cb.ma1) + ra.l2.dot(cb.ml2) +
                           ra.a2.dot(cb.ma2) + (a == b ? ra.cfm : 0.0);
          const Cache& cn = cache_[next + b];
          off_[h](a, b) = ra.l2.dot(cn.ml1) + ra.a2.dot(cn.ma1);
        }
      }
    }
    loop_matrix_[l].factor(diag_, off_);
  }
}

void RowSolver::sweepRow(int i) {
  Row& r = rows[i];
  const Cache& c = cache_[i];
  double lo = r.lo, hi = r.hi;
  if (r.normal >= 0) {
    hi = r.mu * std::max(0.0, rows[r.normal].lambda);
    lo = -hi;
  }
  const double next =
      std::clamp(r.lambda + (r.rhs - velocity(r) - r.cfm * r.lambda) * c.inv_k, lo, hi);
  const double d = next - r.lambda;
  if (d == 0.0) return;
  r.lambda = next;
  apply(r, c, d);
}

void RowSolver::sweepLoop(int l) {
  const Loop& loop = loops[l];
  residual_.resize(loop.hinges);
  for (int h = 0; h < loop.hinges; ++h) {
    for (int a = 0; a < 2; ++a) {
      const Row& r = rows[loop.first_row + 2 * h + a];
      residual_[h][a] = r.rhs - velocity(r) - r.cfm * r.lambda;
    }
  }
  loop_matrix_[l].solve(&residual_);
  for (int h = 0; h < loop.hinges; ++h) {
    for (int a = 0; a < 2; ++a) {
      const int i = loop.first_row + 2 * h + a;
      rows[i].lambda += residual_[h][a];
      apply(rows[i], cache_[i], residual_[h][a]);
    }
  }
}

void RowSolver::solve(int sweeps) {
  prepare();
  // Start from the initial guesses.
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].lambda != 0.0) apply(rows[i], cache_[i], rows[i].lambda);
  }
  const int n = static_cast<int>(rows.size());
  for (int s = 0; s < sweeps; ++s) {
    // Loops and rows alternately forward and backward: neither track is always solved first.
    const int nl = static_cast<int>(loops.size());
    for (int l = 0; l < nl; ++l)
      sweepLoop(s % 2 == 0 ? l : nl - 1 - l);
    if (s % 2 == 0) {
      for (int i = 0; i < n; ++i) {
        if (!in_loop_[i]) sweepRow(i);
      }
    } else {
      for (int i = n; i-- > 0;) {
        if (!in_loop_[i]) sweepRow(i);
      }
    }
  }
}

}  // namespace tracked_planner::physics
