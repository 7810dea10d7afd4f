#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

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
  s = WorldSettings();
  s.chain_solver = "gauss_seidel";
  expectStatus(Status::kInvalidInput, [&] { validate(s); });
  s.chain_solver = "loop_blocks";
  s.chain_warm_start = true;  // QuickStep's own warm start: not the loop-block solver's
  expectStatus(Status::kInvalidInput, [&] { validate(s); });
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

TEST(RobotConfig, ShippedFlipperlessRobotMatchesTheDefaults) {
  const RobotConfig cfg =
      loadRobotConfig(std::string(TP_SOURCE_DIR) + "/config/robot_flipperless.yaml");
  EXPECT_TRUE(cfg.vehicle.flippers.empty());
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

// The default robot: an Absolem-class UGV (main axles 0.5 m apart, wheels 0.089 m, tracks
// 0.097 m wide, four flippers about 0.33 m long, about 35 kg).
TEST(RobotConfig, ShippedDefaultRobotHasFourFlippers) {
  const RobotConfig cfg = loadRobotConfig(std::string(TP_SOURCE_DIR) + "/config/robot.yaml");
  const VehicleParams& v = cfg.vehicle;
  ASSERT_EQ(v.flipperCount(), 4);
  EXPECT_EQ(v.flippers[0].end, FlipperEnd::kFront);
  EXPECT_EQ(v.flippers[1].end, FlipperEnd::kRear);
  double x0 = 1e9, x1 = -1e9;
  for (const WheelParams& w : v.wheels) {
    x0 = std::min(x0, w.x);
    x1 = std::max(x1, w.x);
    EXPECT_DOUBLE_EQ(w.radius, 0.089);
  }
  EXPECT_NEAR(x1 - x0, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(v.track.width, 0.097);
  for (const FlipperParams& f : v.flippers) {
    EXPECT_NEAR(f.pivot_x, f.end == FlipperEnd::kFront ? x1 : x0, 1e-9);  // on the main axle
    EXPECT_NEAR(f.length() + f.tip_radius, 0.33, 0.005);
    EXPECT_GT(f.base_radius, f.tip_radius);  // tapering
    // At angle 0 the flipper's bottom run is in line with the main track's.
    EXPECT_NEAR(f.tip_z - f.tip_radius, f.pivot_z - f.base_radius, 1e-6);
    EXPECT_LT(f.lower, 0.0);
    EXPECT_GT(f.upper, 1.0);
  }
  double mass = v.chassis_mass;
  for (const WheelParams& w : v.wheels)
    mass += 2.0 * w.mass;
  mass += 2.0 * (v.track.track_body_mass + v.track.element_count * v.track.element_mass);
  for (const FlipperParams& f : v.flippers)
    mass += 2.0 * (f.mass + v.flipper.element_count * v.flipper.element_mass);
  EXPECT_GT(mass, 30.0);
  EXPECT_LT(mass, 40.0);
  EXPECT_DOUBLE_EQ(v.flipper.max_torque, 30.0);
  EXPECT_DOUBLE_EQ(v.flipper.max_speed, 0.8);
}

TEST(RobotConfig, BadFlipperUrdfAndYamlAreRejected) {
  const std::string dir = ::testing::TempDir();
  std::ifstream in(std::string(TP_SOURCE_DIR) + "/urdf/tracked_robot.urdf");
  const std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto loadWith = [&](const std::string& text, const std::string& yaml_extra) {
    std::ofstream(dir + "/flipper_robot.urdf") << text;
    std::ofstream(dir + "/flipper_robot.yaml") << "urdf: flipper_robot.urdf\nworld: {step: 0.01}\n"
                                               << yaml_extra;
    return loadRobotConfig(dir + "/flipper_robot.yaml");
  };
  EXPECT_EQ(loadWith(urdf, "").vehicle.flipperCount(), 4);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = urdf;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  // A front flipper turning the wrong way, a missing flipper, a servo without torque, a
  // default posture outside the limits, an unknown key.
  expectStatus(Status::kInvalidInput,
               [&] { loadWith(replaced("<axis xyz=\"0 -1 0\"/>", "<axis xyz=\"0 1 0\"/>"), ""); });
  std::string no_front = urdf;
  const size_t a = no_front.find("<joint name=\"front_left_flipper_joint\"");
  no_front.erase(a, no_front.find("</joint>", a) + 8 - a);
  expectStatus(Status::kInvalidInput, [&] { loadWith(no_front, ""); });
  expectStatus(Status::kInvalidInput, [&] { loadWith(urdf, "flippers:\n  max_torque: 0\n"); });
  expectStatus(Status::kInvalidInput, [&] { loadWith(urdf, "flippers:\n  default_front: 2.5\n"); });
  expectStatus(Status::kInvalidInput, [&] { loadWith(urdf, "flippers:\n  max_torq: 3\n"); });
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
