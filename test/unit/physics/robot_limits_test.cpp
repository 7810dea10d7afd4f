// The terrain graph's robot limits in the robot description (issue 17): geometry from the
// URDF, what the robot can climb from the robot YAML's `limits:`.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "flipper_robot.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/robot_config.h"

namespace tracked_planner::physics {
namespace {

TEST(RobotLimits, DefaultRobotDerivesItsGeometryFromTheUrdf) {
  const RobotLimits& l = test::flipperRobot().limits;
  // Over the tracks and the flippers at their default posture (front 0.6, rear 0.3 rad): the
  // front tip wheel's belt reaches 0.589 m ahead of base_link, the rear's 0.613 m behind; the
  // flippers' outer faces are 0.31 m to each side; the raised front tip's belt tops out
  // 0.196 m above base_link, which sits 0.124 m above the grouser tips.
  EXPECT_NEAR(l.footprint_length, 1.2011, 1e-3);
  EXPECT_NEAR(l.footprint_width, 0.62, 1e-9);
  EXPECT_NEAR(l.min_clearance, 0.3199, 1e-3);
  // The chassis box (0.46 x 0.28 m) reaches 0.02 m below base_link: its underside is 0.104 m
  // above the grouser tips, its corners 0.269 m from the centre.
  EXPECT_NEAR(l.underbody_clearance, 0.104, 1e-3);
  EXPECT_NEAR(l.underbody_radius, 0.2693, 1e-3);
  EXPECT_NEAR(l.underbody_length, 0.46, 1e-9);
  EXPECT_NEAR(l.underbody_width, 0.28, 1e-9);
  // What it climbs in flipper_climbing_test.cpp.
  EXPECT_EQ(l.max_step, 0.25);
  EXPECT_EQ(l.max_gap, 0.55);  // crosses 0.5 m (flipper_planning_test.cpp)
  EXPECT_EQ(l.max_slope_deg, 40.0);
  EXPECT_EQ(l.max_stairs_slope_deg, 40.0);
}

TEST(RobotLimits, FlipperlessRobotKeepsTheGraphsLimits) {
  const RobotLimits& l = test::flipperlessRobot().limits;
  const RobotLimits d;
  EXPECT_EQ(l.footprint_length, d.footprint_length);
  EXPECT_EQ(l.footprint_width, d.footprint_width);
  EXPECT_EQ(l.min_clearance, d.min_clearance);
  EXPECT_EQ(l.max_step, d.max_step);
  EXPECT_EQ(l.max_gap, d.max_gap);
  EXPECT_EQ(l.max_slope_deg, d.max_slope_deg);
  EXPECT_EQ(l.max_stairs_slope_deg, d.max_stairs_slope_deg);
  EXPECT_EQ(l.underbody_clearance, 0.0);  // its YAML switches the underbody check off
  EXPECT_EQ(d.underbody_clearance, 0.0);
  EXPECT_EQ(d.footprint_length, 0.6);
  EXPECT_EQ(d.max_step, 0.2);
  // Its own geometry (0.73 x 0.58 m, 0.39 m high) differs: the YAML overrides it.
  const RobotLimits g = geometryLimits(test::flipperlessRobot().vehicle);
  EXPECT_NEAR(g.footprint_length, 0.73, 1e-9);
  EXPECT_NEAR(g.footprint_width, 0.58, 1e-9);
  EXPECT_NEAR(g.min_clearance, 0.39, 1e-9);
}

TEST(RobotLimits, YamlOverridesGeometryAndIsValidated) {
  const std::string dir = ::testing::TempDir();
  const std::string urdf = std::string(TP_SOURCE_DIR) + "/urdf/tracked_robot.urdf";
  auto load = [&](const std::string& limits) {
    std::ofstream(dir + "/limits_robot.yaml") << "urdf: " << urdf << "\nlimits:\n" << limits;
    return loadRobotConfig(dir + "/limits_robot.yaml").limits;
  };
  const RobotLimits l = load("  max_step: 0.1\n  footprint_length: 1.5\n");
  EXPECT_EQ(l.max_step, 0.1);
  EXPECT_EQ(l.footprint_length, 1.5);
  EXPECT_NEAR(l.footprint_width, 0.62, 1e-9);  // still the URDF's
  EXPECT_EQ(load("  underbody_clearance: 0.0\n").underbody_clearance, 0.0);
  const RobotLimits disc = load("  underbody_radius: 0.2\n");  // a disc, not the URDF's box
  EXPECT_EQ(disc.underbody_radius, 0.2);
  EXPECT_EQ(disc.underbody_length, 0.0);
  EXPECT_EQ(disc.underbody_width, 0.0);
  for (const char* bad : {"  max_step: 0.5\n",             // not below the 0.32 m clearance
                          "  underbody_clearance: 0.4\n",  // not below the clearance
                          "  underbody_length: 0.4\n",     // without its width
                          "  underbody_length: 0.6\n  underbody_width: 0.4\n",  // outside the disc
                          "  max_slope_deg: 95\n", "  max_stairs_slope_deg: 50\n",
                          "  footprint_width: 2.0\n", "  max_stepp: 0.1\n", "  max_step: abc\n"}) {
    try {
      load(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::kInvalidInput) << e.what();
      EXPECT_NE(std::string(e.what()).find("limits."), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tracked_planner::physics
