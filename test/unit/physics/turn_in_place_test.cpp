#include <gtest/gtest.h>

#include "physics_test_utils.h"

namespace tracked_planner::physics {
namespace {

// Left track backwards, right forwards: counter-clockwise (positive yaw) about the centre.
TEST(ChainModel, TurnInPlace) {
  Simulation sim(test::world("flat"), VehicleParams(), ModelType::kChain);
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  const Eigen::Vector2d centre = sim.chassisPose().translation().head<2>();
  sim.setTrackSpeeds(-0.4, 0.4);
  double turned = 0.0;
  double last = test::yawOf(sim.chassisPose());
  double seconds = 0.0;
  while (turned < 2.0 * M_PI && seconds < 60.0) {
    sim.step();
    seconds += sim.stepTime();
    const double yaw = test::yawOf(sim.chassisPose());
    turned += test::wrapAngle(yaw - last);
    last = yaw;
    if (seconds > 2.0) {
      ASSERT_GT(sim.chassisAngularVelocity().z(), 0.0) << "t " << seconds;
    }
  }
  const double drift = (sim.chassisPose().translation().head<2>() - centre).norm();
  std::printf("turn in place: %.2f rad in %.2f s (%.3f rad/s), centre drift %.4f m\n", turned,
              seconds, turned / seconds, drift);
  ASSERT_GE(turned, 2.0 * M_PI) << "less than one revolution in 60 s";
  EXPECT_LT(drift, 0.1);
}

}  // namespace
}  // namespace tracked_planner::physics
