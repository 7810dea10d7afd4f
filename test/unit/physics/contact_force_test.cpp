#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <vector>

#include "flipper_robot.h"
#include "physics_test_utils.h"

namespace tracked_planner::physics {
namespace {

// Total mass of the bodies joined to `root` by the robot's permanent joints.
double connectedMass(dBodyID root) {
  std::set<dBodyID> seen{root};
  std::vector<dBodyID> open{root};
  double mass = 0.0;
  while (!open.empty()) {
    dBodyID b = open.back();
    open.pop_back();
    dMass m;
    dBodyGetMass(b, &m);
    mass += m.mass;
    for (int i = 0; i < dBodyGetNumJoints(b); ++i) {
      dJointID j = dBodyGetJoint(b, i);
      for (int k = 0; k < 2; ++k) {
        dBodyID other = dJointGetBody(j, k);
        if (other && seen.insert(other).second) open.push_back(other);
      }
    }
  }
  return mass;
}

class ContactForces : public ::testing::TestWithParam<ModelType> {};

TEST_P(ContactForces, RecordingLeavesTheMotionBitwiseUnchanged) {
  const RobotConfig& robot = test::flipperRobot();
  const auto map = test::world("rubble:seed=3");
  std::vector<double> end[2];
  for (int record = 0; record < 2; ++record) {
    Simulation sim(map, robot.vehicle, GetParam(), robot.world);
    sim.setRecordContactForces(record == 1);
    sim.placeRobot(1.5, 0.0, 0.0, 0.2);
    sim.setTrackSpeeds(0.5, 0.3);
    sim.run(0.5);
    end[record] = sim.snapshot();
    EXPECT_EQ(record == 1, !sim.contactForces().empty());
    // Each contact names its body's geom, terrain and wheel-link contacts alike.
    for (const ContactForce& c : sim.contactForces())
      ASSERT_EQ(dGeomGetBody(c.geom), c.body);
  }
  ASSERT_EQ(end[0].size(), end[1].size());
  EXPECT_EQ(0, std::memcmp(end[0].data(), end[1].data(), end[0].size() * sizeof(double)));
}

TEST_P(ContactForces, TheFloorCarriesTheSettledRobotsWeight) {
  const RobotConfig& robot = test::flipperRobot();
  Simulation sim(test::world("flat"), robot.vehicle, GetParam(), robot.world);
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  sim.run(1.0);
  sim.setRecordContactForces(true);
  const int steps = 100;
  for (int i = 0; i < steps; ++i)
    sim.step();
  const int ode_steps = steps * sim.substeps();
  Eigen::Vector3d terrain = Eigen::Vector3d::Zero();
  for (const ContactForce& c : sim.contactForces()) {
    if (!c.other) terrain += c.force;
  }
  terrain /= ode_steps;
  const double weight = -robot.world.gravity * connectedMass(sim.vehicleModel().chassis());
  std::printf("%s: terrain carries (%.2f %.2f %.2f) N, weight %.2f N\n",
              toString(GetParam()).c_str(), terrain.x(), terrain.y(), terrain.z(), weight);
  EXPECT_NEAR(terrain.z(), weight, 0.02 * weight);
  EXPECT_LT(std::hypot(terrain.x(), terrain.y()), 0.02 * weight);
}

INSTANTIATE_TEST_SUITE_P(BothModels, ContactForces,
                         ::testing::Values(ModelType::kSurface, ModelType::kChain),
                         [](const auto& info) { return toString(info.param); });

}  // namespace
}  // namespace tracked_planner::physics
