#include <gtest/gtest.h>

#include "physics_test_utils.h"

namespace tracked_planner::physics {
namespace {

Eigen::Isometry3d finalPose(ModelType model, double left, double right, double seconds,
                            double* travelled) {
  Simulation sim(test::world("flat"), VehicleParams(), model);
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  const Eigen::Isometry3d start = sim.chassisPose();
  sim.setTrackSpeeds(left, right);
  *travelled = 0.0;
  Eigen::Vector3d last = start.translation();
  const int steps = static_cast<int>(std::lround(seconds / sim.stepTime()));
  for (int i = 0; i < steps; ++i) {
    sim.step();
    *travelled += (sim.chassisPose().translation() - last).head<2>().norm();
    last = sim.chassisPose().translation();
  }
  return start.inverse() * sim.chassisPose();
}

void compare(double left, double right, double seconds) {
  double d_chain = 0.0, d_surface = 0.0;
  const Eigen::Isometry3d chain = finalPose(ModelType::kChain, left, right, seconds, &d_chain);
  const Eigen::Isometry3d surface =
      finalPose(ModelType::kSurface, left, right, seconds, &d_surface);
  const double gap = (chain.translation() - surface.translation()).head<2>().norm();
  std::printf(
      "controls (%.2f, %.2f) x %.0f s: chain (%.3f, %.3f) surface (%.3f, %.3f), gap %.3f m over "
      "%.3f m\n",
      left, right, seconds, chain.translation().x(), chain.translation().y(),
      surface.translation().x(), surface.translation().y(), gap, d_chain);
  EXPECT_LT(gap, 0.1 * d_chain);
}

TEST(SurfaceModel, AgreesWithChainStraight) {
  compare(0.5, 0.5, 8.0);
}

TEST(SurfaceModel, AgreesWithChainTurning) {
  compare(0.3, 0.5, 8.0);
}

}  // namespace
}  // namespace tracked_planner::physics
