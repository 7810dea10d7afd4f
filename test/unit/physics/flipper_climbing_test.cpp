#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "flipper_robot.h"
#include "physics_test_utils.h"
#include "tracked_planner/terrain/map_loader.h"

namespace tracked_planner::physics {
namespace {

// Open-loop climbs of the default robot (four flippers): track speeds and flipper targets
// written out here, each held for its duration.
struct Command {
  double left, right, front, rear, seconds;
};

struct Outcome {
  double x = 0.0, z = 0.0;
  double max_pitch = 0.0, max_roll = 0.0;  // rad, absolute
  bool chassis_contact = false;
  bool stable = true;
};

constexpr double kDeg = M_PI / 180.0;
// The planner's validity limits (planning::ValidityLimits): roll 45, pitch 50 degrees.
constexpr double kMaxRoll = 45.0 * kDeg;
constexpr double kMaxPitch = 50.0 * kDeg;

// A builtin world, or a scan of one (a `scan:` spec) conditioned at 0.05 m as the planner
// takes sensor maps.
std::shared_ptr<const octomap::OcTree> terrainOf(const std::string& spec) {
  if (spec.rfind("scan:", 0) != 0) return test::world(spec);
  terrain::MapLoadOptions options;
  options.resolution = 0.05;
  options.condition = true;
  return terrain::loadMap(spec, options);
}

Outcome drive(const std::string& spec, ModelType model, double x, double z, double yaw,
              const std::vector<Command>& commands) {
  const RobotConfig& robot = test::flipperRobot();
  Simulation sim(terrainOf(spec), robot.vehicle, model, robot.world);
  sim.setFlipperTargets(commands.front().front, commands.front().rear);
  sim.placeRobot(x, 0.0, z, yaw);
  Outcome out;
  for (const Command& c : commands) {
    sim.setTrackSpeeds(c.left, c.right);
    sim.setFlipperTargets(c.front, c.rear);
    const int steps = static_cast<int>(std::lround(c.seconds / sim.stepTime()));
    for (int i = 0; i < steps && out.stable; ++i) {
      sim.step();
      const Health h = sim.health();
      out.stable = h.stable();
      out.max_pitch = std::max(out.max_pitch, std::abs(h.pitch));
      out.max_roll = std::max(out.max_roll, std::abs(h.roll));
      out.chassis_contact = out.chassis_contact || h.chassis_contact;
    }
  }
  out.x = sim.chassisPose().translation().x();
  out.z = sim.chassisPose().translation().z();
  std::printf(
      "%s (%s): base_link at x %.2f z %.2f, max pitch %.1f roll %.1f deg, chassis "
      "contact %d, stable %d\n",
      spec.c_str(), toString(model).c_str(), out.x, out.z, out.max_pitch / kDeg,
      out.max_roll / kDeg, out.chassis_contact, out.stable);
  return out;
}

const double kGround = test::flipperRobot().vehicle.groundOffset();
const std::string kStairs = "stairs:n=5,rise=0.17,run=0.28";  // landing 0.85 m up from x 3.12

// Up: front flippers raised to meet the first nosing, then in line along the flight so the
// robot spans three nosings, front pair down onto the landing to pull the nose over the top.
const std::vector<Command> kStairsUp{{0.4, 0.4, 0.6, 0.0, 5.0},
                                     {0.4, 0.4, 0.0, 0.0, 9.0},
                                     {0.4, 0.4, -0.6, 0.0, 4.0},
                                     {0.4, 0.4, 0.0, 0.0, 4.0}};
// Down, facing the flight from the landing: rear pair raised off the landing's edge, then all
// in line so the robot lies on the nosings.
const std::vector<Command> kStairsDown{{0.3, 0.3, 0.0, 0.6, 6.0}, {0.3, 0.3, 0.0, 0.0, 8.0}};

void expectUpright(const Outcome& o) {
  EXPECT_TRUE(o.stable);
  EXPECT_LT(o.max_pitch, kMaxPitch);
  EXPECT_LT(o.max_roll, kMaxRoll);
  EXPECT_FALSE(o.chassis_contact);
}

void stairsUp(ModelType model, const std::string& scan = "") {
  const Outcome o = drive(scan + kStairs, model, 0.5, 0.0, 0.0, kStairsUp);
  expectUpright(o);
  EXPECT_GT(o.x, 3.3);  // on the landing
  EXPECT_GT(o.z, 0.85 + 0.8 * kGround);
}

void stairsDown(ModelType model, const std::string& scan = "") {
  const Outcome o = drive(scan + kStairs, model, 4.0, 0.85, M_PI, kStairsDown);
  expectUpright(o);
  EXPECT_LT(o.x, 1.5);  // past the foot of the flight (x = 2 m)
  // A scan's floor voxels hold the points' noise above the floor: their tops are a voxel up.
  EXPECT_LT(o.z, 1.2 * kGround + (scan.empty() ? 0.0 : 0.05));
}

void stepOfQuarterMetre(ModelType model, const std::string& scan = "") {
  const Outcome o = drive(scan + "step:h=0.25", model, 1.0, 0.0, 0.0, {{0.4, 0.4, 0.6, 0.0, 10.0}});
  expectUpright(o);
  EXPECT_GT(o.x, 2.6);
  EXPECT_GT(o.z, 0.25 + 0.8 * kGround);
}

void notAHalfMetreStep(ModelType model, const std::string& scan = "") {
  // The best it can do: flippers up against the riser, then pressing down to rear up.
  for (const std::vector<Command>& attempt :
       {std::vector<Command>{{0.4, 0.4, 0.6, 0.0, 12.0}},
        std::vector<Command>{{0.4, 0.4, 1.2, 0.0, 5.0}, {0.4, 0.4, 0.0, -0.8, 7.0}}}) {
    const Outcome o = drive(scan + "step:h=0.5", model, 1.0, 0.0, 0.0, attempt);
    EXPECT_FALSE(o.x > 2.3 && o.z > 0.5) << "got onto the 0.5 m step";
  }
}

void gap(ModelType model, double width, bool crosses, const std::string& scan = "") {
  const Outcome o = drive(scan + "gap:w=" + std::to_string(width), model, 1.0, 0.0, 0.0,
                          {{0.4, 0.4, 0.0, 0.0, 10.0}});
  if (crosses) {
    expectUpright(o);
    EXPECT_GT(o.x, 2.0 + width + 0.8);
    EXPECT_GT(o.z, 0.8 * kGround);
  } else {
    EXPECT_LT(o.z, -0.2);  // in the trench
  }
}

void ramp(ModelType model, double degrees, bool climbs, const std::string& scan = "") {
  const double top = 2.0 * std::sin(degrees * kDeg);
  const Outcome o = drive(scan + "ramp:angle=" + std::to_string(degrees) + ",length=2", model, 1.0,
                          0.0, 0.0, {{0.4, 0.4, 0.0, 0.0, 14.0}});
  if (climbs) {
    expectUpright(o);
    EXPECT_GT(o.z, top + 0.5 * kGround);
  } else {
    EXPECT_LT(o.z, 0.5 * top);
  }
}

TEST(FlipperClimbing, SurfaceStairsUp) {
  stairsUp(ModelType::kSurface);
}
TEST(FlipperClimbing, SurfaceStairsDown) {
  stairsDown(ModelType::kSurface);
}
TEST(FlipperClimbing, SurfaceStepOfAQuarterMetre) {
  stepOfQuarterMetre(ModelType::kSurface);
}
TEST(FlipperClimbing, SurfaceNotAHalfMetreStep) {
  notAHalfMetreStep(ModelType::kSurface);
}
TEST(FlipperClimbing, SurfaceGapOfThirtyCentimetres) {
  gap(ModelType::kSurface, 0.3, true);
}
TEST(FlipperClimbing, SurfaceNotAGapWiderThanTheRobot) {
  gap(ModelType::kSurface, 1.4, false);
}
TEST(FlipperClimbing, SurfaceThirtyDegreeRamp) {
  ramp(ModelType::kSurface, 30.0, true);
}
TEST(FlipperClimbing, SurfaceNotAFortyFiveDegreeRamp) {
  ramp(ModelType::kSurface, 45.0, false);
}

// Issue 15: each world scanned (range noise sigma 10 mm, 10 % dropout, seeded) gives the clean
// world's outcome, climbs and refusals alike.
const std::string kScanned = "scan:noise=0.01,dropout=0.1,seed=21:builtin:";

TEST(FlipperClimbing, SurfaceScannedWorldsAsClean) {
  stairsUp(ModelType::kSurface, kScanned);
  stairsDown(ModelType::kSurface, kScanned);
  stepOfQuarterMetre(ModelType::kSurface, kScanned);
  notAHalfMetreStep(ModelType::kSurface, kScanned);
  gap(ModelType::kSurface, 0.3, true, kScanned);
  gap(ModelType::kSurface, 1.4, false, kScanned);
  ramp(ModelType::kSurface, 30.0, true, kScanned);
  ramp(ModelType::kSurface, 45.0, false, kScanned);
}

// The chain model (4 substeps of 20 loop-block sweeps, chain ERP 0.95, loops projected past
// 2.5 mm) takes the staircase both ways, the step, the ramp, the 0.3 m gap and the negatives.
TEST(FlipperClimbing, ChainStairsUp) {
  stairsUp(ModelType::kChain);
}
TEST(FlipperClimbing, ChainStairsDown) {
  stairsDown(ModelType::kChain);
}
TEST(FlipperClimbing, ChainStepOfAQuarterMetre) {
  stepOfQuarterMetre(ModelType::kChain);
}
TEST(FlipperClimbing, ChainNotAHalfMetreStep) {
  notAHalfMetreStep(ModelType::kChain);
}
TEST(FlipperClimbing, ChainGapOfThirtyCentimetres) {
  gap(ModelType::kChain, 0.3, true);
}
TEST(FlipperClimbing, ChainNotAGapWiderThanTheRobot) {
  gap(ModelType::kChain, 1.4, false);
}
TEST(FlipperClimbing, ChainThirtyDegreeRamp) {
  ramp(ModelType::kChain, 30.0, true);
}
TEST(FlipperClimbing, ChainNotAFortyFiveDegreeRamp) {
  ramp(ModelType::kChain, 45.0, false);
}
TEST(FlipperClimbing, ChainScannedStepAsClean) {
  stepOfQuarterMetre(ModelType::kChain, kScanned);  // the ramp too (34 s more: not in the suite)
}
TEST(FlipperClimbing, ChainScannedStairsUpAsClean) {
  stairsUp(ModelType::kChain, kScanned);
}

}  // namespace
}  // namespace tracked_planner::physics
