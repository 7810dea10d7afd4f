#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "flipper_robot.h"
#include "physics_test_utils.h"
#include "tracked_planner/terrain/map_loader.h"
#include "tracked_planner/terrain/surface_placement.h"

namespace tracked_planner::physics {
namespace {

// Issue 15's acceptance: a scanned flat floor (0.05 m voxels, range noise sigma 0 / 5 / 10 /
// 20 mm, the plane on a voxel boundary and 2 cm inside a voxel), conditioned as the planner
// conditions sensor maps, drives as builtin:flat does: the same robot on both, within 5 % of
// the distance, at most 2 % of it sideways, turning in place with the same sign within 10 %.
// Sigma 20 mm inside a voxel was met once the median ran again after hole filling.
struct Drive {
  double distance = 0.0;  // along the start heading (m)
  double lateral = 0.0;   // across it (m)
  double yaw = 0.0;       // heading change (rad)
};

Drive drive(const std::shared_ptr<const octomap::OcTree>& map, const RobotConfig& robot,
            ModelType model, double left, double right, double seconds) {
  Simulation sim(map, robot.vehicle, model, robot.world);
  const double z = terrain::placeOnSurface(*map, Eigen::Vector3d::Zero(), {}).position.z();
  sim.placeRobot(0.0, 0.0, z, 0.0);
  const Eigen::Isometry3d start = sim.chassisPose();
  sim.setTrackSpeeds(left, right);
  sim.run(seconds);
  EXPECT_TRUE(sim.health().stable());
  const Eigen::Isometry3d end = sim.chassisPose();
  const Eigen::Vector3d d = start.linear().transpose() * (end.translation() - start.translation());
  return {d.x(), d.y(), test::wrapAngle(test::yawOf(end) - test::yawOf(start))};
}

std::shared_ptr<const octomap::OcTree> conditioned(const std::string& spec) {
  terrain::MapLoadOptions options;
  options.resolution = 0.05;
  options.condition = true;  // as the planner's commands and node take sensor maps
  return terrain::loadMap(spec, options);
}

std::string scannedFloor(double sigma, double dz) {
  char spec[128];
  std::snprintf(spec, sizeof(spec), "scan:noise=%g,dz=%g,seed=11:builtin:flat", sigma, dz);
  return spec;
}

// VehicleParams() and default world settings: the robot the acceptance was set with.
RobotConfig plainRobot() {
  RobotConfig robot;
  robot.vehicle = VehicleParams();
  return robot;
}

// One scanned floor (a scan: spec) against builtin:flat, the same robot on both.
void expectLikeFlat(ModelType model, const std::string& spec,
                    const RobotConfig& robot = plainRobot()) {
  const auto flat = test::world("flat");
  const Drive straight0 = drive(flat, robot, model, 0.5, 0.5, 6.0);
  const Drive turn0 = drive(flat, robot, model, -0.2, 0.2, 3.0);
  const auto map = conditioned(spec);
  const Drive straight = drive(map, robot, model, 0.5, 0.5, 6.0);
  const Drive turn = drive(map, robot, model, -0.2, 0.2, 3.0);
  std::printf("%s %s: %.3f m (flat %.3f), lateral %.3f m, turn %.3f rad (flat %.3f)\n",
              toString(model).c_str(), spec.c_str(), straight.distance, straight0.distance,
              straight.lateral, turn.yaw, turn0.yaw);
  EXPECT_NEAR(straight.distance, straight0.distance, 0.05 * straight0.distance);
  EXPECT_LE(std::abs(straight.lateral), 0.02 * straight.distance);
  EXPECT_GT(turn.yaw * turn0.yaw, 0.0);
  EXPECT_NEAR(turn.yaw, turn0.yaw, 0.1 * std::abs(turn0.yaw));
}

TEST(ScannedFloor, BothModelsDriveAndTurnAsOnFlat) {
  for (const ModelType model : {ModelType::kSurface, ModelType::kChain}) {
    for (const double dz : {0.0, 0.02}) {
      for (const double sigma : {0.0, 0.005, 0.01, 0.02}) {
        SCOPED_TRACE(toString(model) + " sigma " + std::to_string(sigma) + " dz " +
                     std::to_string(dz));
        expectLikeFlat(model, scannedFloor(sigma, dz));
      }
    }
  }
}

// Issue 15's holes: points sparser than the voxels (0.07 m at 0.05 m: 46 % of the columns get
// a sample) or half the samples lost leave holes that conditioning fills, and the floor drives
// as builtin:flat; the start is placed on it. (Sparse with the plane on a voxel boundary is not
// met: one sample per column puts half the tops a cell down at random; docs/findings.md.)
TEST(ScannedFloor, SparseAndDroppedOutFloorsDriveAsFlat) {
  for (const ModelType model : {ModelType::kSurface, ModelType::kChain}) {
    for (const char* spec : {"scan:spacing=0.07,noise=0.005,dz=0.02,seed=12:builtin:flat",
                             "scan:dropout=0.5,noise=0.01,seed=13:builtin:flat"}) {
      SCOPED_TRACE(toString(model) + " " + spec);
      expectLikeFlat(model, spec);
    }
  }
}

// The four-flipper robot (config/robot.yaml) on the roughest floors, surface model (its chain
// runs at about real time): before the median passes after hole filling it turned 1.43 rad on
// sigma 20 mm (builtin:flat 1.57) and 0.62 rad with the plane inside a voxel.
TEST(ScannedFloor, FlipperRobotDrivesAndTurnsAsOnFlat) {
  for (const double dz : {0.0, 0.02}) {
    SCOPED_TRACE("dz " + std::to_string(dz));
    expectLikeFlat(ModelType::kSurface, scannedFloor(0.02, dz), test::flipperRobot());
  }
}

}  // namespace
}  // namespace tracked_planner::physics
