#include <gtest/gtest.h>

#include <cmath>

#include "tracked_planner/planning/motion_predictor.h"

namespace tracked_planner::planning {
namespace {

const Eigen::Vector3d kOrigin = Eigen::Vector3d::Zero();

Eigen::Isometry3d pose(double yaw, double pitch = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return t;
}

TEST(MotionPredictor, StartsFromTheIdealSkidSteerUnicycle) {
  const MotionPredictor p(0.5);
  EXPECT_TRUE(p.predict(pose(0.0), kOrigin, 0.5, 0.5, 2.0).isApprox(Eigen::Vector3d(1, 0, 0)));
  // Headed +y, backwards.
  EXPECT_TRUE(p.predict(pose(M_PI / 2), kOrigin, -0.5, -0.5, 2.0)
                  .isApprox(Eigen::Vector3d(0, -1, 0), 1e-9));
  // Turning in place stays in place.
  EXPECT_LT(p.predict(pose(0.3), kOrigin, -0.4, 0.4, 3.0).norm(), 1e-9);
  // A quarter circle to the left of radius 1: (right - left) / separation = speed = 0.5.
  const Eigen::Vector3d quarter = p.predict(pose(0.0), kOrigin, 0.375, 0.625, M_PI);
  EXPECT_NEAR(quarter.x(), 1.0, 1e-9);
  EXPECT_NEAR(quarter.y(), 1.0, 1e-9);
  // Up a 30 degree slope (pitch is negative nose up about +y).
  const Eigen::Vector3d up = p.predict(pose(0.0, -M_PI / 6), kOrigin, 0.5, 0.5, 2.0);
  EXPECT_NEAR(up.z(), 0.5, 1e-9);
  EXPECT_NEAR(up.x(), std::cos(M_PI / 6), 1e-9);
}

TEST(MotionPredictor, FitsTheGainsOfSimulatedMotions) {
  MotionPredictor p(0.5);
  // A robot that drives at 80 % of its command and turns at 40 % of the ideal rate.
  for (int i = 0; i < 50; ++i) {
    const double left = 0.2 + 0.01 * i;
    const double right = 0.6 - 0.005 * i;
    const double seconds = 1.0 + 0.02 * i;
    const double rate = 0.4 * (right - left) / 0.5;
    const double turn = rate * seconds;
    const double speed = 0.8 * 0.5 * (left + right);
    const Eigen::Vector3d to(speed / rate * std::sin(turn), speed / rate * (1 - std::cos(turn)),
                             0.0);
    p.observe(pose(0.0), kOrigin, pose(turn), to, left, right, seconds);
  }
  EXPECT_NEAR(p.turnGain(), 0.4, 0.05);  // the prior of one radian at gain 1 weighs in
  EXPECT_NEAR(p.speedGain(), 0.8, 0.05);
  EXPECT_NEAR(p.predict(pose(0.0), kOrigin, 0.5, 0.5, 1.0).x(), 0.5 * p.speedGain(), 1e-9);
}

TEST(MotionPredictor, RefusesANonPositiveSeparation) {
  EXPECT_THROW(MotionPredictor(0.0), std::invalid_argument);
  EXPECT_THROW(MotionPredictor(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace tracked_planner::planning
