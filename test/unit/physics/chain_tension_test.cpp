#include <gtest/gtest.h>

#include <cmath>

#include "flipper_robot.h"
#include "physics_test_utils.h"
#include "tracked_planner/physics/chain_track_model.h"

namespace tracked_planner::physics {
namespace {

// Issue 16: settled on flat, every tensioner pushes with its pretension within 20 %, and the
// chain carries it: the idler stands still inside its travel (off both stops, where a stop
// rather than the links would take the force; the inner one is a little inside the built
// position) and the hinges stay closed.
void expectPretensionCarried(const RobotConfig& robot) {
  Simulation sim(test::world("flat"), robot.vehicle, ModelType::kChain, robot.world);
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  sim.run(1.0);
  const auto& chain = dynamic_cast<const ChainTrackModel&>(sim.vehicleModel());
  ASSERT_EQ(chain.loopCount(), 6);
  std::vector<double> before;
  for (int loop = 0; loop < chain.loopCount(); ++loop)
    before.push_back(chain.tensionerTravel(loop));
  sim.run(0.5);
  const double travel = robot.vehicle.track.tensioner_travel;
  for (int loop = 0; loop < chain.loopCount(); ++loop) {
    const double pretension =
        loop < 2 ? robot.vehicle.track.tension : robot.vehicle.flipper.tension;
    const double force = chain.tensionerForce(loop);
    const double at = chain.tensionerTravel(loop);
    std::printf(
        "loop %d: tensioner %.1f N (pretension %.0f), travel %.1f mm (%.2f mm in 0.5 s), "
        "worst hinge %.2f mm, gap sum %.1f mm\n",
        loop, force, pretension, 1e3 * at, 1e3 * (at - before[loop]),
        1e3 * chain.loopHingeError(loop), 1e3 * chain.loopHingeGapSum(loop));
    EXPECT_NEAR(force, pretension, 0.2 * pretension) << "loop " << loop;
    EXPECT_LT(at, travel - 0.005) << "loop " << loop << " idler at its outer stop";
    EXPECT_GT(at, 0.0005 - ChainTrackModel::kInnerStopClearance)
        << "loop " << loop << " idler at its inner stop";
    EXPECT_LT(std::abs(at - before[loop]), 0.002) << "loop " << loop << " idler still moving";
    EXPECT_LT(chain.loopHingeError(loop), 0.005) << "loop " << loop;
  }
}

// The shipped robot's spring tensioners (350 N main, 200 N flippers on springs of 10 000 /
// 3 000 N/m, links seated on their pitch line, idlers stopped 3 mm inside their built
// positions): 353-354 N and 199-201 N settled with the loop blocks (the bounds 280 / 160).
TEST(ChainTension, SettledOnFlatTheChainCarriesThePretension) {
  expectPretensionCarried(test::flipperRobot());
}

// Constant-force tensioners (tensioner_stiffness 0, main tracks and flippers) hold it: the
// idler moves out by what the sinking and the hinges take up, and the chain carries the force.
TEST(ChainTension, ConstantForceTensionersAreCarriedSettled) {
  RobotConfig robot = test::flipperRobot();
  robot.vehicle.track.tensioner_stiffness = 0.0;
  robot.vehicle.flipper.tensioner_stiffness = 0.0;
  expectPretensionCarried(robot);
}

}  // namespace
}  // namespace tracked_planner::physics
