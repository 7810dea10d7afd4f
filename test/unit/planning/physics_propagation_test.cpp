#include <gtest/gtest.h>

#include <cstring>

#include <ompl/base/ScopedState.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "planning_test_utils.h"
#include "tracked_planner/physics/simulation.h"
#include "tracked_planner/planning/physics_propagator.h"
#include "tracked_planner/planning/physics_state_space.h"
#include "tracked_planner/planning/physics_validity_checker.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::planning {
namespace {
namespace ob = ompl::base;
namespace oc = ompl::control;

struct Fixture {
  physics::RobotConfig robot = test::shippedRobot();
  std::shared_ptr<octomap::OcTree> map = terrain::makeBuiltinWorld("flat", 0.05).tree;
  std::unique_ptr<physics::Simulation> sim;
  std::shared_ptr<PhysicsStateSpace> space;
  oc::SpaceInformationPtr si;
  std::shared_ptr<PhysicsPropagator> propagator;

  explicit Fixture(physics::ModelType model = physics::ModelType::kSurface) {
    sim = std::make_unique<physics::Simulation>(map, robot.vehicle, model, robot.world);
    sim->placeRobot(0.0, 0.0, 0.0, 0.0);
    space = std::make_shared<PhysicsStateSpace>(
        sim->snapshotSize(),
        Eigen::AlignedBox3d(Eigen::Vector3d(-3, -4, -1), Eigen::Vector3d(13, 4, 2)),
        robot.vehicle.groundOffset());
    auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, 2);
    ob::RealVectorBounds b(2);
    b.setLow(-1.0);
    b.setHigh(1.0);
    cspace->setBounds(b);
    si = std::make_shared<oc::SpaceInformation>(space, cspace);
    auto pool = std::make_shared<SimulationPool>([this, model] {
      return std::make_unique<physics::Simulation>(map, robot.vehicle, model, robot.world);
    });
    propagator = std::make_shared<PhysicsPropagator>(si.get(), space.get(), pool);
    si->setStatePropagator(propagator);
    si->setStateValidityChecker(
        std::make_shared<PhysicsValidityChecker>(si.get(), space.get(), ValidityLimits()));
    si->setPropagationStepSize(0.1);
    si->setMinMaxControlDuration(1, 20);
    si->setup();
  }

  ob::ScopedState<> start() const {
    ob::ScopedState<> s(space);
    sim->snapshot(PhysicsStateSpace::snapshot(s.get()));
    space->setFlags(s.get(), 0);
    return s;
  }
};

TEST(PhysicsStateSpace, ChassisPoseMatchesTheSimulation) {
  Fixture f;
  const auto s = f.start();
  const Eigen::Isometry3d expected = f.sim->chassisPose();
  EXPECT_TRUE(f.space->chassisPose(s.get()).isApprox(expected, 1e-12));
  EXPECT_NEAR(f.space->contactPoint(s.get()).z(), 0.0, 0.03);  // standing on z = 0
}

TEST(PhysicsPropagator, PropagationIsASimulationAndIsDeterministic) {
  Fixture f;
  const auto s = f.start();
  oc::Control* u = f.si->allocControl();
  auto* v = u->as<oc::RealVectorControlSpace::ControlType>()->values;
  v[0] = 0.5;
  v[1] = 0.5;
  ob::ScopedState<> a(f.space), b(f.space);
  f.propagator->propagate(s.get(), u, 1.0, a.get());
  f.propagator->propagate(s.get(), u, 1.0, b.get());
  EXPECT_EQ(std::memcmp(PhysicsStateSpace::snapshot(a.get()), PhysicsStateSpace::snapshot(b.get()),
                        sizeof(double) * f.space->getDimension()),
            0);
  // It moved forward about 0.5 m in 1 s and stayed valid.
  const double dx = f.space->chassisPosition(a.get()).x() - f.space->chassisPosition(s.get()).x();
  EXPECT_GT(dx, 0.3);
  EXPECT_LT(dx, 0.6);
  EXPECT_TRUE(f.si->isValid(a.get()));
  // Ten propagations of 0.1 s give exactly the one of 1 s: restoring a snapshot in the middle
  // of a motion changes nothing, so plans and their continuous re-simulation agree.
  ob::ScopedState<> c = s;
  for (int i = 0; i < 10; ++i) {
    ob::ScopedState<> next(f.space);
    f.propagator->propagate(c.get(), u, 0.1, next.get());
    c = next;
  }
  for (std::size_t i = 0; i < f.space->snapshotSize(); ++i) {
    ASSERT_EQ(PhysicsStateSpace::snapshot(a.get())[i], PhysicsStateSpace::snapshot(c.get())[i])
        << i;
  }
  f.si->freeControl(u);
}

TEST(PhysicsValidityChecker, FlagsAndAttitudeMakeStatesInvalid) {
  Fixture f;
  auto s = f.start();
  EXPECT_TRUE(f.si->isValid(s.get()));
  f.space->setFlags(s.get(), kFlagChassisContact);
  EXPECT_FALSE(f.si->isValid(s.get()));
  f.space->setFlags(s.get(), kFlagNonFinite);
  EXPECT_FALSE(f.si->isValid(s.get()));
  f.space->setFlags(s.get(), 0);
  // Rolled 90 degrees about x: a roll-over.
  double* q = PhysicsStateSpace::snapshot(s.get()) + PhysicsStateSpace::kChassisQuaternion;
  const Eigen::Quaterniond rolled(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  q[0] = rolled.w();
  q[1] = rolled.x();
  q[2] = rolled.y();
  q[3] = rolled.z();
  EXPECT_FALSE(f.si->isValid(s.get()));
}

}  // namespace
}  // namespace tracked_planner::planning
