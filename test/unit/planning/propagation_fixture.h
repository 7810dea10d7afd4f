#pragma once

#include <memory>

#include <ompl/base/ScopedState.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "planning_test_utils.h"
#include "tracked_planner/physics/simulation.h"
#include "tracked_planner/planning/physics_propagator.h"
#include "tracked_planner/planning/physics_state_space.h"
#include "tracked_planner/planning/physics_validity_checker.h"
#include "tracked_planner/terrain/builtin_worlds.h"

namespace tracked_planner::test {

/// @brief An OMPL control problem over the physical state on `flat`: the robot at the origin,
/// the physics propagator, the validity checker, 0.1 s propagation steps, chassis positions
/// bounded by `bounds`. Controls are the two track speeds (flippers hold the default posture).
/// OMPL's RNGs are seeded first, so what a test samples is the same on every run.
struct PropagationFixture {
  physics::RobotConfig robot = shippedRobot();
  std::shared_ptr<octomap::OcTree> map = terrain::makeBuiltinWorld("flat", 0.05).tree;
  std::unique_ptr<physics::Simulation> sim;
  std::shared_ptr<planning::PhysicsStateSpace> space;
  ompl::control::SpaceInformationPtr si;
  std::shared_ptr<planning::PhysicsPropagator> propagator;

  explicit PropagationFixture(physics::ModelType model = physics::ModelType::kSurface,
                              const Eigen::AlignedBox3d& bounds = Eigen::AlignedBox3d(
                                  Eigen::Vector3d(-3, -4, -1), Eigen::Vector3d(13, 4, 2))) {
    seedOmpl(1);
    sim = std::make_unique<physics::Simulation>(map, robot.vehicle, model, robot.world);
    sim->placeRobot(0.0, 0.0, 0.0, 0.0);
    space = std::make_shared<planning::PhysicsStateSpace>(sim->snapshotSize(), bounds,
                                                          robot.vehicle.groundOffset());
    auto cspace = std::make_shared<ompl::control::RealVectorControlSpace>(space, 2);
    ompl::base::RealVectorBounds b(2);
    b.setLow(-1.0);
    b.setHigh(1.0);
    cspace->setBounds(b);
    si = std::make_shared<ompl::control::SpaceInformation>(space, cspace);
    auto pool = std::make_shared<planning::SimulationPool>([this, model] {
      return std::make_unique<physics::Simulation>(map, robot.vehicle, model, robot.world);
    });
    propagator = std::make_shared<planning::PhysicsPropagator>(
        si.get(), space.get(), pool,
        planning::ControlLayout(robot.vehicle, planning::FlipperControl::kFixed));
    si->setStatePropagator(propagator);
    si->setStateValidityChecker(std::make_shared<planning::PhysicsValidityChecker>(
        si.get(), space.get(), planning::ValidityLimits()));
    si->setPropagationStepSize(0.1);
    si->setMinMaxControlDuration(1, 20);
    si->setup();
  }

  ompl::base::ScopedState<> start() const {
    ompl::base::ScopedState<> s(space);
    sim->snapshot(planning::PhysicsStateSpace::snapshot(s.get()));
    space->setFlags(s.get(), 0);
    return s;
  }
};

}  // namespace tracked_planner::test
