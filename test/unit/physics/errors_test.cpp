#include <gtest/gtest.h>

#include <fstream>

#include "physics_test_utils.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/robot_config.h"

namespace tracked_planner::physics {
namespace {

void expectStatus(Status status, const std::function<void()>& f) {
  try {
    f();
    ADD_FAILURE() << "no error thrown";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), status) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST(Errors, BadVehicleParameters) {
  auto bad = [](const std::function<void(VehicleParams&)>& edit) {
    VehicleParams p;
    edit(p);
    expectStatus(Status::kInvalidInput, [&] { validate(p); });
    expectStatus(Status::kInvalidInput,
                 [&] { Simulation(test::world("flat"), p, ModelType::kChain); });
  };
  bad([](VehicleParams& p) { p.track.element_count = 0; });
  bad([](VehicleParams& p) { p.wheels[0].radius = -0.08; });
  bad([](VehicleParams& p) { p.track.element_length = 0.6; });   // longer than the circumference
  bad([](VehicleParams& p) { p.track.element_length = 0.06; });  // longer than the pitch
  bad([](VehicleParams& p) { p.track.element_count = 8; });      // pitch too long to wrap a wheel
  bad([](VehicleParams& p) { p.chassis_mass = std::nan(""); });
  bad([](VehicleParams& p) { p.wheels.pop_back(); });  // no idler
  bad([](VehicleParams& p) { p.track_y = 0.1; });      // tracks inside the chassis
  EXPECT_NO_THROW(validate(VehicleParams()));
}

TEST(Errors, BadWorldSettings) {
  WorldSettings s;
  s.step = 0.0;
  expectStatus(Status::kInvalidInput, [&] { validate(s); });
  s = WorldSettings();
  s.track_terrain.mu = -1.0;
  expectStatus(Status::kInvalidInput,
               [&] { Simulation(test::world("flat"), VehicleParams(), ModelType::kSurface, s); });
}

TEST(Errors, StartInsideTheTerrainOrOffTheMap) {
  Simulation sim(test::world("step:h=0.5"), VehicleParams(), ModelType::kChain);
  expectStatus(Status::kInvalidStart,
               [&] { sim.placeRobot(2.3, 0.0, 0.0, 0.0); });  // inside the step
  expectStatus(Status::kInvalidStart,
               [&] { sim.placeRobot(0.0, 0.0, -0.3, 0.0); });  // under the ground
  expectStatus(Status::kInvalidStart, [&] { sim.placeRobot(50.0, 0.0, 0.0, 0.0); });  // off the map
  expectStatus(Status::kInvalidStart, [&] { sim.placeRobot(std::nan(""), 0.0, 0.0, 0.0); });
  EXPECT_NO_THROW(sim.placeRobot(0.0, 0.0, 0.0, 0.0));
  EXPECT_NO_THROW(sim.placeRobot(3.0, 0.0, 0.5, 0.0));  // on top of the step
}

TEST(Errors, NullMapAndUnknownModel) {
  expectStatus(Status::kInvalidInput,
               [] { Simulation(nullptr, VehicleParams(), ModelType::kChain); });
  expectStatus(Status::kInvalidInput, [] { modelTypeFromString("tank"); });
  EXPECT_EQ(modelTypeFromString("surface"), ModelType::kSurface);
}

TEST(RobotConfig, ShippedFilesLoadAndMatchTheDefaults) {
  const RobotConfig cfg = loadRobotConfig(std::string(TP_SOURCE_DIR) + "/config/robot.yaml");
  const VehicleParams d;
  EXPECT_DOUBLE_EQ(cfg.vehicle.chassis_length, d.chassis_length);
  EXPECT_DOUBLE_EQ(cfg.vehicle.chassis_z, d.chassis_z);
  EXPECT_DOUBLE_EQ(cfg.vehicle.track_y, d.track_y);
  ASSERT_EQ(cfg.vehicle.wheels.size(), d.wheels.size());
  for (size_t i = 0; i < d.wheels.size(); ++i) {
    EXPECT_EQ(cfg.vehicle.wheels[i].role, d.wheels[i].role);
    EXPECT_DOUBLE_EQ(cfg.vehicle.wheels[i].x, d.wheels[i].x);
    EXPECT_DOUBLE_EQ(cfg.vehicle.wheels[i].z, d.wheels[i].z);
    EXPECT_DOUBLE_EQ(cfg.vehicle.wheels[i].radius, d.wheels[i].radius);
  }
  EXPECT_EQ(cfg.vehicle.track.element_count, d.track.element_count);
  EXPECT_DOUBLE_EQ(cfg.vehicle.track.element_mass, d.track.element_mass);
  EXPECT_EQ(cfg.world.iterations, WorldSettings().iterations);
  EXPECT_EQ(cfg.world.surface_iterations, WorldSettings().surface_iterations);
  EXPECT_EQ(cfg.world.chain_substeps, WorldSettings().chain_substeps);
  EXPECT_DOUBLE_EQ(cfg.world.track_terrain.mu2, WorldSettings().track_terrain.mu2);
  const double length = d.wheels.back().x - d.wheels.front().x + 2.0 * (d.pitchRadius() + 0.0275);
  EXPECT_GT(length, 0.5);
  EXPECT_LT(length, 0.8);
  const double width = 2.0 * d.track_y + d.track.width;
  EXPECT_GT(width, 0.4);
  EXPECT_LT(width, 0.6);
}

TEST(RobotConfig, BadYamlIsRejectedWithTheKey) {
  const std::string path = ::testing::TempDir() + "/bad_robot.yaml";
  std::ofstream(path) << "track:\n  element_count: 40\n  elemnt_mass: 1\n";
  try {
    loadRobotConfig(path);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::kInvalidInput);
    EXPECT_NE(std::string(e.what()).find("elemnt_mass"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "track:\n  element_count: -3\n";
  expectStatus(Status::kInvalidInput, [&] { loadRobotConfig(path); });
}

}  // namespace
}  // namespace tracked_planner::physics
