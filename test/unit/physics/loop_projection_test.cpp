#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include <Eigen/Dense>

#include "flipper_robot.h"
#include "physics_test_utils.h"
#include "tracked_planner/physics/chain_track_model.h"
#include "tracked_planner/physics/loop_projection.h"

namespace tracked_planner::physics {
namespace {

using Link = LoopProjection::Link;

// A closed loop of n links of pitch 2 h on a stadium (two half circles of radius r joined by
// straight runs of length s), as the chain model builds one.
std::vector<Link> stadium(int n, double h, double mass, double inertia) {
  // Equal chords on a regular polygon: the simplest exactly closed loop.
  std::vector<Link> links(n);
  const double radius = h / std::sin(M_PI / n);
  for (int i = 0; i < n; ++i) {
    const double a0 = 2.0 * M_PI * i / n, a1 = 2.0 * M_PI * (i + 1) / n;
    Link& l = links[i];
    l.x = 0.5 * radius * (std::cos(a0) + std::cos(a1));
    l.z = 0.5 * radius * (std::sin(a0) + std::sin(a1));
    l.theta = 0.5 * (a0 + a1) + 0.5 * M_PI;
    l.inv_mass = 1.0 / mass;
    l.inv_inertia = 1.0 / inertia;
  }
  return links;
}

// The dense J (2n x 3n) of the hinge rows at `links`.
Eigen::MatrixXd jacobian(const std::vector<Link>& links, double h) {
  const int n = static_cast<int>(links.size());
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(2 * n, 3 * n);
  for (int i = 0; i < n; ++i) {
    const int k = (i + 1) % n;
    const Eigen::Vector2d ti(-std::sin(links[i].theta), std::cos(links[i].theta));
    const Eigen::Vector2d tk(-std::sin(links[k].theta), std::cos(links[k].theta));
    j.block<2, 2>(2 * i, 3 * i) = Eigen::Matrix2d::Identity();
    j.block<2, 1>(2 * i, 3 * i + 2) = h * ti;
    j.block<2, 2>(2 * i, 3 * k) = -Eigen::Matrix2d::Identity();
    j.block<2, 1>(2 * i, 3 * k + 2) = h * tk;
  }
  return j;
}

TEST(LoopProjection, ClosesEveryHingeOfAPerturbedLoop) {
  const unsigned seed = 20261221;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int n : {24, 40}) {
    const double h = 0.02;
    std::vector<Link> links = stadium(n, h, 0.08, 1.8e-5);
    EXPECT_LT(LoopProjection::maxGap(links, h), 1e-12);
    for (Link& l : links) {
      l.x += 2e-3 * noise(rng);
      l.z += 2e-3 * noise(rng);
      l.theta += 0.05 * noise(rng);
    }
    const std::vector<Link> before = links;
    LoopProjection projection;
    const double gap = projection.projectPositions(&links, h, 4, 1e-10);
    EXPECT_GT(gap, 1e-3) << "seed " << seed;
    EXPECT_LT(LoopProjection::maxGap(links, h), 1e-10) << "seed " << seed << " n " << n;
    // The first Newton step is the dense least-(M-)norm correction: compare one step.
    std::vector<Link> once = before;
    LoopProjection single;
    single.projectPositions(&once, h, 1, 0.0);
    const Eigen::MatrixXd j = jacobian(before, h);
    Eigen::VectorXd minv(3 * n), c(2 * n);
    for (int i = 0; i < n; ++i) {
      minv.segment<3>(3 * i) << before[i].inv_mass, before[i].inv_mass, before[i].inv_inertia;
      const int k = (i + 1) % n;
      c.segment<2>(2 * i) << before[i].x + h * std::cos(before[i].theta) - before[k].x +
                                 h * std::cos(before[k].theta),
          before[i].z + h * std::sin(before[i].theta) - before[k].z + h * std::sin(before[k].theta);
    }
    const Eigen::MatrixXd k = j * minv.asDiagonal() * j.transpose();
    const Eigen::VectorXd dq = -(minv.asDiagonal() * (j.transpose() * k.ldlt().solve(c)));
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
      worst = std::max(worst, std::abs(once[i].x - before[i].x - dq(3 * i)));
      worst = std::max(worst, std::abs(once[i].z - before[i].z - dq(3 * i + 1)));
      worst = std::max(worst, std::abs(once[i].theta - before[i].theta - dq(3 * i + 2)));
    }
    EXPECT_LT(worst, 1e-12) << "seed " << seed << " n " << n;
  }
}

TEST(LoopProjection, VelocitiesKeepNoHingeRateAndOnlyLoseTheSeparatingPart) {
  const unsigned seed = 4243;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const int n = 40;
  const double h = 0.02;
  const std::vector<Link> links = stadium(n, h, 0.08, 1.8e-5);
  std::vector<Eigen::Vector3d> v(n);
  for (Eigen::Vector3d& q : v)
    q = Eigen::Vector3d(noise(rng), noise(rng), 10.0 * noise(rng));
  const std::vector<Eigen::Vector3d> v0 = v;
  LoopProjection projection;
  projection.projectVelocities(links, h, &v);
  const Eigen::MatrixXd j = jacobian(links, h);
  Eigen::VectorXd x(3 * n), x0(3 * n);
  for (int i = 0; i < n; ++i) {
    x.segment<3>(3 * i) = v[i];
    x0.segment<3>(3 * i) = v0[i];
  }
  EXPECT_LT((j * x).lpNorm<Eigen::Infinity>(), 1e-10) << "seed " << seed;
  // Projecting again changes nothing (a projection), and a rigid spin of the loop is kept.
  projection.projectVelocities(links, h, &v);
  for (int i = 0; i < n; ++i)
    EXPECT_LT((v[i] - x.segment<3>(3 * i)).norm(), 1e-10);
  // The loop turning rigidly in its plane at 1 rad/s: (x, z) moves along (-z, x), theta by 1.
  std::vector<Eigen::Vector3d> spin(n);
  for (int i = 0; i < n; ++i)
    spin[i] = Eigen::Vector3d(-links[i].z, links[i].x, 1.0);
  const std::vector<Eigen::Vector3d> spin0 = spin;
  projection.projectVelocities(links, h, &spin);
  for (int i = 0; i < n; ++i)
    EXPECT_LT((spin[i] - spin0[i]).norm(), 1e-10) << "link " << i;
}

// The chain model with world.chain_projection: with positions (mode 2) every step ends with the
// hinges closed and the links on their planes; in every mode (velocities only, a link rate cap)
// a snapshot restores the motion bitwise (the projection reads only the bodies' state), in the
// same world and in a fresh one. With a threshold (the shipped robot's) positions are projected
// only where a loop opened past it.
void expectProjectedChainRestoresBitwise(int mode, double max_rate, double threshold = 0.0) {
  RobotConfig robot = test::flipperRobot();
  robot.world.chain_projection = mode;
  robot.world.chain_link_max_rate = max_rate;
  robot.world.chain_projection_threshold = threshold;
  auto map = test::world("rubble:seed=3");
  auto make = [&] { return Simulation(map, robot.vehicle, ModelType::kChain, robot.world); };
  Simulation a = make();
  a.placeRobot(1.5, 0.0, 0.0, 0.2);
  a.setTrackSpeeds(0.8, -0.6);
  a.setFlipperTargets(-0.3, 0.9);
  a.run(0.5);
  const std::vector<double> snap = a.snapshot();
  const auto& chain = dynamic_cast<const ChainTrackModel&>(a.vehicleModel());
  auto drive = [mode, threshold](Simulation& sim) {
    double worst_hinge = 0.0, worst_planar = 0.0;
    for (int i = 0; i < 50; ++i) {
      sim.step();
      const Health h = sim.health();
      worst_hinge = std::max(worst_hinge, h.max_hinge_error);
      worst_planar = std::max(worst_planar, h.max_planar_error);
    }
    if (mode != 3 && threshold == 0.0) {
      EXPECT_LT(worst_hinge, 1e-5) << "mode " << mode;
      EXPECT_LT(worst_planar, 1e-9) << "mode " << mode;
    } else if (mode != 3) {
      EXPECT_LE(worst_planar, threshold) << "mode " << mode;
    }
    return sim.snapshot();
  };
  const std::vector<double> first = drive(a);
  EXPECT_GT(chain.unprojectedHingeGap(), 0.0);  // the solve left something to close
  a.restore(snap.data());
  const std::vector<double> again = drive(a);
  Simulation fresh = make();
  fresh.restore(snap.data());
  const std::vector<double> other = drive(fresh);
  ASSERT_EQ(first.size(), again.size());
  EXPECT_EQ(0, std::memcmp(first.data(), again.data(), first.size() * sizeof(double)))
      << "mode " << mode;
  EXPECT_EQ(0, std::memcmp(first.data(), other.data(), first.size() * sizeof(double)))
      << "mode " << mode;
}

TEST(ChainProjection, ClosesTheLoopsAndRestoresBitwise) {
  expectProjectedChainRestoresBitwise(2, 0.0);
}

TEST(ChainProjection, VelocitiesOnlyAndRateCapRestoreBitwise) {
  expectProjectedChainRestoresBitwise(3, 0.0);
  expectProjectedChainRestoresBitwise(2, 60.0);
  expectProjectedChainRestoresBitwise(2, 0.0, 0.0025);
}

}  // namespace
}  // namespace tracked_planner::physics
