#include <gtest/gtest.h>

#include <cstring>

#include <ompl/base/ScopedState.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "propagation_fixture.h"
#include "tracked_planner/planning/contact_goal.h"
#include "tracked_planner/planning/physics_propagator.h"
#include "tracked_planner/planning/physics_state_space.h"

namespace tracked_planner::planning {
namespace {
namespace ob = ompl::base;
namespace oc = ompl::control;
using Fixture = test::PropagationFixture;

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
  f.space->setFlags(s.get(), kFlagConstraint);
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

// The goal region as the ranker and KPIECE1's cells see it: contains() tests without recording
// the goal as reached, gap() is the metric distance outside the disc, and the projection's
// fourth coordinate separates goal states.
TEST(PhysicsStateSpace, ProjectionTellsGoalStatesApart) {
  Fixture f;
  const ob::ScopedState<> s = f.start();
  const Eigen::Vector3d contact = f.space->contactPoint(s.get());
  ContactGoal near(f.si, f.space.get(), contact + Eigen::Vector3d(0.3, 0.0, 0.0), 0.5);
  ContactGoal far(f.si, f.space.get(), contact + Eigen::Vector3d(3.0, 0.0, 0.0), 0.5);
  EXPECT_TRUE(near.contains(s.get()));
  EXPECT_FALSE(near.reached());
  EXPECT_FALSE(far.contains(s.get()));
  EXPECT_NEAR(near.gap(contact), -0.2, 1e-9);
  EXPECT_NEAR(far.gap(contact), 2.5, 1e-9);

  EXPECT_EQ(f.space->getDefaultProjection()->getDimension(), 3u);
  Eigen::VectorXd p(4);
  for (const ContactGoal* goal : {&near, &far}) {
    f.space->separateGoalInProjection(
        [goal](const ob::State* state) { return goal->contains(state); });
    const auto projection = f.space->getDefaultProjection();
    ASSERT_EQ(projection->getDimension(), 4u);
    projection->project(s.get(), p);
    EXPECT_EQ(p[3], goal == &near ? 1.0 : 0.0);
    EXPECT_NEAR((p.head<3>() - f.space->chassisPosition(s.get())).norm(), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace tracked_planner::planning
