#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flipper_robot.h"
#include "physics_test_utils.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/physics/chain_track_model.h"
#include "tracked_planner/physics/ode_body.h"
#include "tracked_planner/physics/ode_runtime.h"
#include "tracked_planner/physics/ode_world.h"
#include "tracked_planner/physics/world_stepper.h"

namespace tracked_planner::physics {
namespace {

// A small mechanism with every joint kind the stepper reads, each in `mask`: a powered hinge
// with stops (1), a fixed joint (2), a hinge2 whose first axis is a spring (suspension ERP /
// CFM, 4), a user-mode angular motor (8) and a prismatic-rotoide joint powered into its low
// stop (32) on a free base (16: on the ground, two friction contacts).
std::vector<dBodyID> buildMechanism(OdeWorld& world, std::mt19937* rng, int mask) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  dWorldID w = world.world();
  std::vector<dBodyID> bodies;
  for (int i = 0; i < 5; ++i) {
    dBodyID b = dBodyCreate(w);
    dMass m;
    // Body 4 is a chain link (0.08 kg, spinning): its gyroscopic term is ODE's too.
    if (i == 4) {
      dMassSetBoxTotal(&m, 0.08, 0.05, 0.097, 0.035);
    } else {
      dMassSetBoxTotal(&m, 1.0 + 0.3 * i, 0.3, 0.2, 0.1);
    }
    dBodySetMass(b, &m);
    dBodySetPosition(b, 0.4 * i, 0.1 * u(*rng), 0.05 + 0.1 * i);
    dBodySetLinearVel(b, u(*rng), u(*rng), u(*rng));
    const double spin = i == 4 ? 30.0 : 1.0;
    dBodySetAngularVel(b, spin * u(*rng), spin * u(*rng), spin * u(*rng));
    bodies.push_back(b);
  }
  if (mask & 1) {
    dJointID hinge = dJointCreateHinge(w, nullptr);
    dJointAttach(hinge, bodies[1], bodies[0]);
    dJointSetHingeAnchor(hinge, 0.2, 0.0, 0.1);
    dJointSetHingeAxis(hinge, 0.0, 1.0, 0.0);
    dJointSetHingeParam(hinge, dParamFMax, 3.0);
    dJointSetHingeParam(hinge, dParamVel, 2.0);
    dJointSetHingeParam(hinge, dParamLoStop, -0.1);
    dJointSetHingeParam(hinge, dParamHiStop, 0.1);
  }
  if (mask & 2) {
    dJointID fixed = dJointCreateFixed(w, nullptr);
    dJointAttach(fixed, bodies[2], bodies[1]);
    dJointSetFixed(fixed);
  }
  if (mask & 4) {
    dJointID hinge2 = dJointCreateHinge2(w, nullptr);
    dJointAttach(hinge2, bodies[0], bodies[3]);
    dJointSetHinge2Anchor(hinge2, 1.2, 0.0, 0.35);
    const dReal axis1[3] = {0.0, 0.0, 1.0}, axis2[3] = {0.0, 1.0, 0.0};
    dJointSetHinge2Axes(hinge2, axis1, axis2);
    dJointSetHinge2Param(hinge2, dParamLoStop, 0.0);
    dJointSetHinge2Param(hinge2, dParamHiStop, 0.0);
    dJointSetHinge2Param(hinge2, dParamSuspensionERP, 0.3);
    dJointSetHinge2Param(hinge2, dParamSuspensionCFM, 1e-3);
  }
  if (mask & 8) {
    dJointID motor = dJointCreateAMotor(w, nullptr);
    dJointAttach(motor, bodies[4], bodies[0]);
    dJointSetAMotorMode(motor, dAMotorUser);
    dJointSetAMotorNumAxes(motor, 2);
    dJointSetAMotorAxis(motor, 0, 2, 1.0, 0.0, 0.0);
    dJointSetAMotorAxis(motor, 1, 2, 0.0, 0.0, 1.0);
    dJointSetAMotorParam(motor, dParamFMax, dInfinity);
    dJointSetAMotorParam(motor, dParamFMax2, 0.5);
    dJointSetAMotorParam(motor, dParamVel, 0.3);
    dJointSetAMotorParam(motor, dParamVel2, -1.0);
  }
  if (mask & 32) {
    dJointID pr = dJointCreatePR(w, nullptr);
    dJointAttach(pr, bodies[2], bodies[3]);
    dJointSetPRAnchor(pr, 1.2, 0.0, 0.35);
    dJointSetPRAxis1(pr, 0.8, 0.0, 0.6);
    dJointSetPRAxis2(pr, 0.0, 1.0, 0.0);
    dJointSetPRParam(pr, dParamLoStop, 0.0);
    dJointSetPRParam(pr, dParamHiStop, 0.05);
    dJointSetPRParam(pr, dParamFMax, 2.0);
    dJointSetPRParam(pr, dParamVel, -0.5);
  }
  return bodies;
}

void addGroundContacts(OdeWorld& world, dBodyID base) {
  ContactMaterial m;
  m.mu = 0.7;
  m.mu2 = 0.4;
  m.soft_erp = 0.5;
  m.soft_cfm = 1e-4;
  const Eigen::Vector3d along = Eigen::Vector3d::UnitX();
  for (double x : {-0.1, 0.1}) {
    dContactGeom g{};
    g.pos[0] = x;
    g.pos[2] = 0.0;
    g.normal[2] = 1.0;
    g.depth = 0.004;
    world.addContact(g, base, nullptr, m, &along);
  }
}

// The stepper builds the rows QuickStep builds: converged, both give the same velocities.
TEST(WorldStepper, StepsLikeAConvergedQuickStep) {
  ensureOdeThread();
  // One joint kind at a time, the contacts, and pairs of them (a fixed joint between a hinge and
  // a hinge2 converges too slowly for a tight comparison: 1e-2 m/s apart after 1 000 sweeps).
  for (int mask : {0, 1, 2, 4, 8, 16, 32, 5, 12, 17, 24, 36}) {
    WorldSettings settings;
    settings.step = 0.01;
    settings.iterations = 1000;
    settings.cfm = 1e-7;
    std::mt19937 rng_a(5), rng_b(5);
    OdeWorld quick(settings), own(settings);
    dWorldSetQuickStepW(quick.world(), 1.0);
    const std::vector<dBodyID> a = buildMechanism(quick, &rng_a, mask);
    const std::vector<dBodyID> b = buildMechanism(own, &rng_b, mask);
    own.setStepper(std::make_unique<WorldStepper>(
        own.world(), b, std::vector<WorldStepper::LoopSpec>{}, settings.iterations));
    for (int step = 0; step < 3; ++step) {
      if (mask & 16) {
        addGroundContacts(quick, a[0]);
        addGroundContacts(own, b[0]);
      }
      quick.step(1);
      own.step(1);
      for (size_t i = 0; i < a.size(); ++i) {
        const Eigen::Vector3d va(dBodyGetLinearVel(a[i])), vb(dBodyGetLinearVel(b[i]));
        const Eigen::Vector3d wa(dBodyGetAngularVel(a[i])), wb(dBodyGetAngularVel(b[i]));
        EXPECT_LT((va - vb).norm(), 1e-4) << "mask " << mask << " step " << step << " body " << i;
        EXPECT_LT((wa - wb).norm(), 1e-4) << "mask " << mask << " step " << step << " body " << i;
        EXPECT_LT((bodyPosition(a[i]) - bodyPosition(b[i])).norm(), 1e-5)
            << "mask " << mask << " body " << i;
      }
    }
  }
}

// Joints it does not model are refused with a typed error, not stepped wrongly.
TEST(WorldStepper, RejectsJointsItDoesNotModel) {
  ensureOdeThread();
  const auto expectRejected = [](auto&& join) {
    OdeWorld world{WorldSettings()};
    std::vector<dBodyID> bodies = {dBodyCreate(world.world()), dBodyCreate(world.world())};
    join(world.world(), bodies);
    try {
      WorldStepper(world.world(), bodies, {}, 10);
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), Status::kInvalidInput) << e.what();
    }
  };
  expectRejected([](dWorldID w, const std::vector<dBodyID>& b) {
    dJointAttach(dJointCreateSlider(w, nullptr), b[0], b[1]);
  });
  expectRejected([](dWorldID w, const std::vector<dBodyID>& b) {  // a powered rotoide
    dJointID pr = dJointCreatePR(w, nullptr);
    dJointAttach(pr, b[0], b[1]);
    dJointSetPRParam(pr, dParamFMax2, 1.0);
  });
  expectRejected([](dWorldID w, const std::vector<dBodyID>& b) {  // a body it does not step
    dJointAttach(dJointCreateHinge(w, nullptr), b[0], dBodyCreate(w));
  });
}

RobotConfig loopBlockRobot() {
  RobotConfig robot = test::flipperRobot();
  robot.world.chain_solver = "loop_blocks";
  robot.world.chain_substeps = 4;
  return robot;
}

// Every sweep solves the loops' hinges directly (and the rows start from the last step's
// impulses): at 4 substeps the settled chain carries its pretension almost exactly, where
// QuickStep needs 6 substeps to come within 20 %.
TEST(WorldStepper, LoopBlocksCarryThePretensionAtFourSubsteps) {
  const RobotConfig robot = loopBlockRobot();
  Simulation sim(test::world("flat"), robot.vehicle, ModelType::kChain, robot.world);
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  sim.run(1.5);
  const auto& chain = dynamic_cast<const ChainTrackModel&>(sim.vehicleModel());
  for (int loop = 0; loop < chain.loopCount(); ++loop) {
    const double pretension =
        loop < 2 ? robot.vehicle.track.tension : robot.vehicle.flipper.tension;
    std::printf("loop %d: tensioner %.1f N (pretension %.0f), worst hinge %.2f mm\n", loop,
                chain.tensionerForce(loop), pretension, 1e3 * chain.loopHingeError(loop));
    EXPECT_NEAR(chain.tensionerForce(loop), pretension, 0.05 * pretension) << "loop " << loop;
    EXPECT_LT(chain.loopHingeError(loop), 0.001) << "loop " << loop;
  }
}

// The same commands give the same motion bitwise; a restored snapshot starts the solver cold,
// so it repeats a run restored from the same snapshot, not the uninterrupted one.
TEST(WorldStepper, LoopBlocksAreDeterministic) {
  const RobotConfig robot = loopBlockRobot();
  std::vector<double> end[2];
  std::vector<double> restored[2];
  for (int run = 0; run < 2; ++run) {
    Simulation sim(test::world("flat"), robot.vehicle, ModelType::kChain, robot.world);
    sim.placeRobot(0.0, 0.0, 0.0, 0.0);
    sim.setTrackSpeeds(0.4, -0.2);
    sim.setFlipperTargets(0.2, -0.1);
    sim.run(0.5);
    const std::vector<double> snap = sim.snapshot();
    sim.run(0.5);
    end[run] = sim.snapshot();
    sim.restore(snap.data());
    sim.run(0.5);
    restored[run] = sim.snapshot();
  }
  EXPECT_EQ(end[0], end[1]);
  EXPECT_EQ(restored[0], restored[1]);
}

}  // namespace
}  // namespace tracked_planner::physics
