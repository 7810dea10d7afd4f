// Chain-model replays of planner control sequences (the benchmark's "valid in chain" check).
//
// The chain replays that ended 18 m to 18 km from their goal were robots that drove off the
// map's edge and fell (18 km is a minute of free fall), not a numerical blow-up: on the ground
// the chain stays bounded, and in the air it keeps its momentum exactly. These tests replay the
// two halves of that story; the figures are read from the robot description, never hard-coded.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <ode/ode.h>

#include "physics_test_utils.h"
#include "tracked_planner/physics/robot_config.h"

namespace tracked_planner::physics {
namespace {

struct Control {
  double left, right, seconds;
};

// The flipper-less robot: these replays were measured on it.
RobotConfig robot() {
  return loadRobotConfig(std::string(TP_SOURCE_DIR) + "/config/robot_flipperless.yaml");
}

// Mass-weighted position and velocity of all bodies (the robot's centre of mass).
void centreOfMass(const Simulation& sim, Eigen::Vector3d* position, Eigen::Vector3d* velocity) {
  double total = 0.0;
  position->setZero();
  velocity->setZero();
  for (dBodyID b : sim.vehicleModel().bodies()) {
    dMass m;
    dBodyGetMass(b, &m);
    const dReal* p = dBodyGetPosition(b);
    const dReal* v = dBodyGetLinearVel(b);
    total += m.mass;
    *position += m.mass * Eigen::Vector3d(p[0], p[1], p[2]);
    *velocity += m.mass * Eigen::Vector3d(v[0], v[1], v[2]);
  }
  *position /= total;
  *velocity /= total;
}

// A surface-model plan's opening on builtin:flat (seed 4 of the flat-far scenario at k = 1):
// a pivot turn, then a hard reversal out of it. Its chain replay tipped onto the front incline
// (33 degrees), whipped its links at 120 rad/s, opened hinges by 4.9 cm and later left the map.
// Replays the sequence with `cfg`, asserting the bounds at every step; the worst hinge gap.
double replayReversal(const RobotConfig& cfg) {
  Simulation sim(test::world("flat"), cfg.vehicle, ModelType::kChain, cfg.world);
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  const std::vector<Control> controls = {
      {0.1759, 0.1752, 1.7}, {0.8381, -0.4099, 0.5}, {-0.5996, -0.2346, 1.4}};
  const double v_max = cfg.vehicle.track.max_speed;
  Eigen::Vector3d com0, v;
  centreOfMass(sim, &com0, &v);
  double t = 0.0, worst_com_speed = 0.0, worst_body_speed = 0.0, worst_hinge = 0.0;
  for (const Control& c : controls) {
    sim.setTrackSpeeds(c.left, c.right);
    const long steps = std::lround(c.seconds / sim.stepTime());
    for (long i = 0; i < steps; ++i) {
      sim.step();
      t += sim.stepTime();
      const Health h = sim.health();
      EXPECT_TRUE(h.stable()) << "t " << t << ": non-finite " << h.non_finite << ", body speed "
                              << h.max_linear_speed << " m/s, spin " << h.max_angular_speed;
      if (!h.stable()) return worst_hinge;
      Eigen::Vector3d com;
      centreOfMass(sim, &com, &v);
      // The robot as a whole never outruns its tracks, and never gets further than they carry it.
      EXPECT_LT(v.head<2>().norm(), 1.25 * v_max) << "t " << t;
      EXPECT_LT((com - com0).head<2>().norm(), v_max * t + 0.05) << "t " << t;
      EXPECT_LT(std::abs(com.z() - com0.z()), 0.1) << "t " << t;
      // Links may whip (a slack chain), but not fly: a few times the track speed at most.
      EXPECT_LT(h.max_linear_speed, 4.0 * v_max) << "t " << t;
      // The loop stays closed: no hinge opens by more than two link pitches.
      EXPECT_LT(h.max_hinge_error, 0.1) << "t " << t;
      worst_com_speed = std::max(worst_com_speed, v.head<2>().norm());
      worst_body_speed = std::max(worst_body_speed, h.max_linear_speed);
      worst_hinge = std::max(worst_hinge, h.max_hinge_error);
      if (::testing::Test::HasFailure()) return worst_hinge;
    }
  }
  std::printf(
      "reversal out of a pivot (%d substeps): robot speed <= %.2f m/s, body speed <= "
      "%.2f m/s, hinge gap <= %.4f m, final pitch %.1f deg\n",
      cfg.world.chain_substeps, worst_com_speed, worst_body_speed, worst_hinge,
      sim.health().pitch * 180.0 / M_PI);
  return worst_hinge;
}

// A surface-model plan's opening on builtin:flat (seed 4 of the flat-far scenario at k = 1):
// a pivot turn, then a hard reversal out of it. Its chain replay tipped onto the front incline
// (33 degrees), whipped its links at 120 rad/s, opened hinges by 3-5 cm and later left the map.
TEST(ChainReplay, ReversalOutOfAPivotStaysBounded) {
  replayReversal(robot());
}

// Two substeps per step hold the slack chain together (3 cm -> a few mm at 10 ms steps), and a
// substepped step stays a pure function of the snapshot.
TEST(ChainReplay, SubstepsHoldTheChainTogetherAndStayDeterministic) {
  RobotConfig cfg = robot();
  cfg.world.chain_substeps = 2;
  EXPECT_LT(replayReversal(cfg), 0.01);
  Simulation sim(test::world("flat"), cfg.vehicle, ModelType::kChain, cfg.world);
  sim.placeRobot(0.0, 0.0, 0.0, 0.0);
  sim.setTrackSpeeds(-0.6, 0.4);
  sim.run(0.3);
  const std::vector<double> from = sim.snapshot();
  sim.run(0.2);
  const std::vector<double> a = sim.snapshot();
  sim.restore(from.data());
  sim.run(0.2);
  EXPECT_EQ(sim.snapshot(), a);
}

// Driving straight off the map's edge: once nothing supports it, the robot falls with exactly
// gravity and keeps its horizontal velocity, and the planner's "exploding" flag (body speed over
// HealthLimits::max_linear_speed) fires only when the fall itself has made the robot that fast.
void expectFreeFallOffTheEdge(const RobotConfig& cfg) {
  Simulation sim(test::world("flat:ymin=-2,ymax=2"), cfg.vehicle, ModelType::kChain, cfg.world);
  sim.placeRobot(0.0, 0.0, 0.0, M_PI / 2.0);  // heading +y, towards the edge at y = 2 m
  sim.setTrackSpeeds(cfg.vehicle.track.max_speed, cfg.vehicle.track.max_speed);
  const double g = -cfg.world.gravity;
  const double limit = HealthLimits().max_linear_speed;
  Eigen::Vector3d com, v, v_left = Eigen::Vector3d::Zero();
  double t = 0.0, t_left = -1.0, worst_dv = 0.0, worst_dvz = 0.0;
  double t_exploding = -1.0, com_speed_exploding = 0.0;
  while (t < 6.0) {
    sim.step();
    t += sim.stepTime();
    centreOfMass(sim, &com, &v);
    const Health h = sim.health();
    ASSERT_FALSE(h.non_finite) << "t " << t;
    if (t_left < 0.0) {
      // Airborne once the whole robot is half a metre below the ground it drove on.
      if (com.z() < -0.5) {
        t_left = t;
        v_left = v;
      }
      continue;
    }
    const double fall = t - t_left;
    worst_dv = std::max(worst_dv, (v - v_left).head<2>().norm());
    worst_dvz = std::max(worst_dvz, std::abs(v.z() - (v_left.z() - g * fall)));
    if (h.exploding && t_exploding < 0.0) {
      t_exploding = t;
      com_speed_exploding = v.norm();
    }
  }
  ASSERT_GT(t_left, 0.0) << "the robot never left the map";
  std::printf(
      "off the edge at t = %.2f s, %.2f m/s across: horizontal velocity change %.2e m/s, "
      "vertical off free fall by %.2e m/s, z %.1f m after %.1f s\n",
      t_left, v_left.head<2>().norm(), worst_dv, worst_dvz, com.z(), t - t_left);
  EXPECT_LT(worst_dv, 1e-6);
  EXPECT_LT(worst_dvz, 1e-6);
  ASSERT_GT(t_exploding, 0.0) << "a 6 s drive ending in a fall exceeds the speed bound";
  // The flag fires because the fall made the whole robot fast, not because a body flailed: the
  // centre of mass then moves at the bound to within how fast a body moves relative to it (the
  // chain circulates at up to twice the track speed; the body also turns a little as it falls),
  // and never faster than the fastest body a step before plus a step of gravity.
  const double relative = 2.0 * cfg.vehicle.track.max_speed + 0.5;
  std::printf("exploding after %.2f s of free fall, centre of mass at %.2f m/s\n",
              t_exploding - t_left, com_speed_exploding);
  EXPECT_GT(com_speed_exploding, limit - relative);
  EXPECT_LT(com_speed_exploding, limit + g * sim.stepTime() + 1e-6);
}

TEST(ChainReplay, DrivingOffTheMapEdgeIsAFreeFall) {
  expectFreeFallOffTheEdge(robot());
}

// The loop projection's velocity part is an impulse between the links and their carrier, so
// it keeps the robot's momentum (holding the carrier instead changed it by 1.7 cm/s here).
TEST(ChainReplay, ProjectedChainFallsFreelyToo) {
  RobotConfig cfg = robot();
  cfg.world.chain_projection = 2;
  expectFreeFallOffTheEdge(cfg);
  cfg.world.chain_projection = 3;
  expectFreeFallOffTheEdge(cfg);
}

}  // namespace
}  // namespace tracked_planner::physics
