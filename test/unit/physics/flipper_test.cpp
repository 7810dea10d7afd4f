#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <utility>

#include "flipper_robot.h"
#include "physics_test_utils.h"

namespace tracked_planner::physics {
namespace {

class Flippers : public ::testing::TestWithParam<ModelType> {
 protected:
  Simulation make(const RobotConfig& robot = test::flipperRobot()) const {
    return Simulation(test::world("flat"), robot.vehicle, GetParam(), robot.world);
  }
};

// An unloaded flipper (tip in the air) reaches its target within 2 degrees in at most
// angle / speed limit + 0.5 s.
TEST_P(Flippers, ServoReachesAnUnloadedTarget) {
  Simulation sim = make();
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  const std::vector<double> start = sim.flipperAngles();
  const double front = 1.4, rear = 1.2;
  sim.setFlipperTargets(front, rear);
  const double speed = test::flipperRobot().vehicle.flipper.max_speed;
  const double deadline = std::max(front - start[0], rear - start[2]) / speed + 0.5;  // seconds
  const double tolerance = 2.0 * M_PI / 180.0;
  double reached = -1.0;
  for (int i = 0; i < 400 && reached < 0.0; ++i) {
    sim.step();
    const std::vector<double> a = sim.flipperAngles();
    if (std::abs(a[0] - front) < tolerance && std::abs(a[1] - front) < tolerance &&
        std::abs(a[2] - rear) < tolerance && std::abs(a[3] - rear) < tolerance) {
      reached = (i + 1) * sim.stepTime();
    }
  }
  std::printf("%s: flippers reached (%.2f, %.2f) in %.2f s (deadline %.2f s)\n",
              toString(GetParam()).c_str(), front, rear, reached, deadline);
  ASSERT_GT(reached, 0.0);
  EXPECT_LE(reached, deadline);
  // Not faster than the speed limit allows.
  EXPECT_GE(reached, (front - start[0]) / speed - 0.05);
  EXPECT_FALSE(sim.health().chassis_contact);
}

// With a torque limit below what carrying the robot takes, the servos saturate and the chassis
// stays where it was; with enough torque the same press lifts it. Enough is more than the
// default 30 N m: carrying a quarter of the ~37 kg robot on a 0.29 m flipper takes about 26 N m
// flat out, and the braked belts' tips slide outward as the flippers turn down, against
// mu 0.8 of the normal force at a lever of L sin(angle): about 34 N m at 0.2 rad. The converged
// chain lifts 0.002 m at 30 N m, 0.184 m at 45 (docs/findings.md, 12-21 19:00).
TEST_P(Flippers, TorqueLimitBoundsWhatTheFlippersLift) {
  auto pressDown = [&](double max_torque, bool* saturated) {
    RobotConfig robot = test::flipperRobot();
    robot.vehicle.flipper.max_torque = max_torque;
    Simulation sim = make(robot);
    sim.setFlipperTargets(0.0, 0.0);
    sim.placeRobot(0.0, 0.0, 0.0, 0.0);
    const double z0 = sim.chassisPose().translation().z();
    sim.setFlipperTargets(-0.8, -0.8);
    *saturated = false;
    for (int i = 0; i < 300; ++i) {
      sim.step();
      *saturated = *saturated || sim.health().flipper_saturated;
    }
    return sim.chassisPose().translation().z() - z0;
  };
  bool saturated_weak = false, saturated_strong = false;
  const double weak = pressDown(10.0, &saturated_weak);
  const double enough = 1.5 * test::flipperRobot().vehicle.flipper.max_torque;
  const double strong = pressDown(enough, &saturated_strong);
  std::printf("%s: lifted %.3f m at 10 N m, %.3f m at %.0f N m\n", toString(GetParam()).c_str(),
              weak, strong, enough);
  EXPECT_LT(weak, 0.01);
  EXPECT_TRUE(saturated_weak);
  EXPECT_GT(strong, 0.1);
}

// Flipper angles, rates and servo targets are part of the snapshot: restoring it replays a
// flipper motion bitwise, in the same world and in a fresh one.
TEST_P(Flippers, SnapshotRestoresFlipperMotionBitwise) {
  Simulation a = make();
  a.placeRobot(0.0, 0.0, 0.0, 0.0);
  a.setTrackSpeeds(0.4, 0.3);
  a.setFlipperTargets(1.0, -0.2);
  a.run(0.5);
  const std::vector<double> snap = a.snapshot();
  ASSERT_EQ(snap.size(), a.snapshotSize());
  auto drive = [](Simulation& sim) {
    sim.setTrackSpeeds(0.4, 0.3);
    sim.run(0.5);
    sim.setFlipperTargets(0.2, 0.9);
    sim.run(0.5);
    return sim.snapshot();
  };
  const std::vector<double> first = drive(a);
  a.setFlipperTargets(-1.0, -1.0);  // changed after the snapshot: restore must undo it
  a.restore(snap.data());
  EXPECT_EQ(a.flipperTargets(), (std::vector<double>{1.0, 1.0, -0.2, -0.2}));
  const std::vector<double> again = drive(a);
  Simulation fresh = make();
  fresh.restore(snap.data());
  const std::vector<double> other = drive(fresh);
  ASSERT_EQ(first.size(), again.size());
  EXPECT_EQ(0, std::memcmp(first.data(), again.data(), first.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(first.data(), other.data(), first.size() * sizeof(double)));
}

// Targets outside the joint limits are clamped to them, and a flipper driven into its stop is
// reported at its limit.
TEST_P(Flippers, TargetsAreClampedToTheJointLimits) {
  Simulation sim = make();
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  const FlipperParams& front = test::flipperRobot().vehicle.flippers[0];
  sim.setFlipperTargets(10.0, std::nan(""));
  EXPECT_NEAR(sim.flipperTargets()[0], front.upper, 0.006);
  EXPECT_LT(sim.flipperTargets()[0], front.upper);
  EXPECT_DOUBLE_EQ(sim.flipperTargets()[2], test::flipperRobot().vehicle.flipper.default_rear);
  sim.run((front.upper - sim.flipperAngles()[0]) / 0.8 + 1.0);
  EXPECT_TRUE(sim.health().flipper_at_limit);
  EXPECT_NEAR(sim.flipperAngles()[0], front.upper, 0.01);
}

// Flat ground with the default posture (front 0.6, rear 0.3 rad: neither pair touches):
// straight within 5 % of the commanded speed and 2 % drift, turning in place the right way.
TEST_P(Flippers, StraightAndTurningOnFlat) {
  Simulation sim = make();
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  sim.setTrackSpeeds(0.5, 0.5);
  sim.run(1.0);  // past the drive's ramp
  const Eigen::Vector3d p0 = sim.chassisPose().translation();
  sim.run(8.0);
  const Eigen::Vector3d d = sim.chassisPose().translation() - p0;
  const double speed = d.head<2>().norm() / 8.0;
  const double drift = std::abs(d.y()) / d.head<2>().norm();
  const double yaw0 = test::yawOf(sim.chassisPose());
  sim.setTrackSpeeds(0.4, -0.4);
  sim.run(1.0);
  const double turned = test::wrapAngle(test::yawOf(sim.chassisPose()) - yaw0);
  std::printf("%s: straight %.4f m/s, drift %.2f %%, turned %.1f deg in 1 s\n",
              toString(GetParam()).c_str(), speed, 100.0 * drift, turned * 180.0 / M_PI);
  EXPECT_NEAR(speed, 0.5, 0.025);
  EXPECT_LT(drift, 0.02);
  EXPECT_LT(turned, -10.0 * M_PI / 180.0);  // left forward, right back: clockwise
  EXPECT_TRUE(sim.health().stable());
}

INSTANTIATE_TEST_SUITE_P(Models, Flippers,
                         ::testing::Values(ModelType::kChain, ModelType::kSurface),
                         [](const auto& info) { return toString(info.param); });

// The two models agree on flat ground: final poses within 10 % of the distance driven, on a
// straight run and on an arc.
TEST(FlipperModels, SurfaceAgreesWithChainOnFlat) {
  const RobotConfig& robot = test::flipperRobot();
  for (const auto& [left, right] : {std::pair{0.5, 0.5}, std::pair{0.3, 0.6}}) {
    Eigen::Vector3d end[2];
    double distance = 0.0;
    for (ModelType model : {ModelType::kChain, ModelType::kSurface}) {
      Simulation sim(test::world("flat"), robot.vehicle, model, robot.world);
      sim.placeRobot(0.0, 0.0, 0.0, 0.0);
      sim.setTrackSpeeds(left, right);
      Eigen::Vector3d last = sim.chassisPose().translation();
      double travelled = 0.0;
      for (int i = 0; i < 600; ++i) {
        sim.step();
        travelled += (sim.chassisPose().translation() - last).head<2>().norm();
        last = sim.chassisPose().translation();
      }
      end[model == ModelType::kSurface] = last;
      if (model == ModelType::kChain) distance = travelled;
    }
    const double gap = (end[0] - end[1]).head<2>().norm();
    std::printf(
        "(%.1f, %.1f) for 6 s: chain (%.3f, %.3f), surface (%.3f, %.3f): %.3f m apart "
        "over %.2f m\n",
        left, right, end[0].x(), end[0].y(), end[1].x(), end[1].y(), gap, distance);
    EXPECT_LT(gap, 0.1 * distance);
  }
}

}  // namespace
}  // namespace tracked_planner::physics
