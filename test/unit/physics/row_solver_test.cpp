#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "tracked_planner/physics/cyclic_block_tridiagonal.h"
#include "tracked_planner/physics/row_solver.h"

namespace tracked_planner::physics {
namespace {

// A closed ring of n bodies with random masses, inertias and velocities; row pair i joins a
// point of body i to a point of body i + 1 along x and z (a planar hinge, as a chain loop's).
RowSolver ring(int n, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RowSolver s;
  for (int i = 0; i < n; ++i) {
    RowSolver::Body b;
    b.inv_mass = 1.0 / (0.05 + 0.05 * (u(*rng) + 1.0));
    b.inv_inertia = Eigen::Vector3d(1e3, 1e3, 1e3).asDiagonal();
    b.inv_inertia *= 1.0 + 0.5 * u(*rng);
    b.v = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
    b.w = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
    s.bodies.push_back(b);
  }
  const Eigen::Vector3d axes[2] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()};
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d r1(0.02, 0.01 * u(*rng), 0.005 * u(*rng));
    const Eigen::Vector3d r2(-0.02, 0.01 * u(*rng), 0.005 * u(*rng));
    for (const Eigen::Vector3d& a : axes) {
      RowSolver::Row r;
      r.b1 = i;
      r.b2 = (i + 1) % n;
      r.l1 = a;
      r.a1 = r1.cross(a);
      r.l2 = -a;
      r.a2 = -r2.cross(a);
      r.rhs = 0.01 * u(*rng);
      r.cfm = 1e-6;
      s.rows.push_back(r);
    }
  }
  s.loops.push_back({0, n});
  return s;
}

double velocity(const RowSolver& s, const RowSolver::Row& r) {
  double v = 0.0;
  if (r.b1 >= 0) v += r.l1.dot(s.bodies[r.b1].v) + r.a1.dot(s.bodies[r.b1].w);
  if (r.b2 >= 0) v += r.l2.dot(s.bodies[r.b2].v) + r.a2.dot(s.bodies[r.b2].w);
  return v;
}

TEST(CyclicBlockTridiagonal, SolvesLikeADenseFactorisation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {3, 4, 7, 40}) {
    // A = B B^T + I for a cyclic block-bidiagonal B: symmetric, positive definite, and cyclic
    // block tridiagonal.
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    for (int i = 0; i < n; ++i) {
      for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 2; ++c) {
          b(2 * i + r, 2 * i + c) = u(rng);
          b(2 * i + r, 2 * ((i + 1) % n) + c) = u(rng);
        }
      }
    }
    const Eigen::MatrixXd a = b * b.transpose() + Eigen::MatrixXd::Identity(2 * n, 2 * n);
    std::vector<Eigen::Matrix2d> diag(n), off(n);
    for (int i = 0; i < n; ++i) {
      diag[i] = a.block<2, 2>(2 * i, 2 * i);
      off[i] = a.block<2, 2>(2 * i, 2 * ((i + 1) % n));
    }
    CyclicBlockTridiagonal m;
    m.factor(diag, off);
    Eigen::VectorXd rhs(2 * n);
    std::vector<Eigen::Vector2d> x(n);
    for (int i = 0; i < n; ++i) {
      x[i] = Eigen::Vector2d(u(rng), u(rng));
      rhs.segment<2>(2 * i) = x[i];
    }
    m.solve(&x);
    const Eigen::VectorXd dense = a.ldlt().solve(rhs);
    for (int i = 0; i < n; ++i)
      EXPECT_LT((x[i] - dense.segment<2>(2 * i)).norm(), 1e-10) << "n " << n << " block " << i;
  }
}

// One sweep solves a loop's rows exactly: the slow modes Gauss-Seidel leaves are not left.
TEST(RowSolver, OneSweepSolvesALoopExactly) {
  std::mt19937 rng(11);
  for (int n : {3, 24, 40}) {
    RowSolver s = ring(n, &rng);
    s.solve(1);
    for (const RowSolver::Row& r : s.rows)
      EXPECT_NEAR(velocity(s, r) + r.cfm * r.lambda, r.rhs, 1e-10) << "n " << n;
  }
}

// A box pressed onto the ground and pushed sideways: the normal row stays compressive and the
// friction rows inside +/- mu of it; pulled off the ground, the contact lets go.
TEST(RowSolver, ContactRowsKeepTheirBoundsAndCone) {
  for (double push : {-1.0, 1.0}) {
    RowSolver s;
    RowSolver::Body b;
    b.inv_mass = 1.0;
    b.inv_inertia = Eigen::Matrix3d::Identity();
    b.v = Eigen::Vector3d(2.0, -1.0, push);
    s.bodies.push_back(b);
    RowSolver::Row n;
    n.b1 = 0;
    n.l1 = Eigen::Vector3d::UnitZ();
    n.lo = 0.0;
    s.rows.push_back(n);
    for (const Eigen::Vector3d t : {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}) {
      RowSolver::Row f;
      f.b1 = 0;
      f.l1 = t;
      f.normal = 0;
      f.mu = 0.5;
      s.rows.push_back(f);
    }
    s.solve(50);
    const double normal = s.rows[0].lambda;
    if (push < 0.0) {
      EXPECT_NEAR(normal, 1.0, 1e-9);  // stops the approach: J v = 0
      EXPECT_NEAR(s.bodies[0].v.z(), 0.0, 1e-9);
    } else {
      EXPECT_EQ(normal, 0.0);  // separating: no pull
      EXPECT_NEAR(s.bodies[0].v.z(), push, 1e-12);
    }
    for (int i = 1; i < 3; ++i)
      EXPECT_LE(std::abs(s.rows[i].lambda), 0.5 * normal + 1e-12);
  }
}

}  // namespace
}  // namespace tracked_planner::physics
