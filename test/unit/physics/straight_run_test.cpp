#include <gtest/gtest.h>

#include "physics_test_utils.h"

namespace tracked_planner::physics {
namespace {

TEST(ChainModel, StraightRunOnFlat) {
  Simulation sim(test::world("flat"), VehicleParams(), ModelType::kChain);
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  const Eigen::Isometry3d start = sim.chassisPose();
  sim.setTrackSpeeds(0.5, 0.5);
  sim.run(10.0);
  const Eigen::Isometry3d end = sim.chassisPose();
  const Eigen::Vector3d d = end.translation() - start.translation();
  const double distance = d.head<2>().norm();
  const double speed = distance / 10.0;
  const double heading = std::abs(test::wrapAngle(test::yawOf(end) - test::yawOf(start)));
  const Health h = sim.health();
  std::printf(
      "straight: distance %.3f m speed %.4f m/s lateral %.4f m heading %.3f deg planar %.2e m "
      "hinge %.2e m\n",
      distance, speed, d.y(), heading * 180.0 / M_PI, h.max_planar_error, h.max_hinge_error);
  EXPECT_NEAR(speed, 0.5, 0.025);
  EXPECT_LT(std::abs(d.y()), 0.02 * distance);
  EXPECT_LT(heading, 2.0 * M_PI / 180.0);
  EXPECT_TRUE(h.stable());
}

}  // namespace
}  // namespace tracked_planner::physics
