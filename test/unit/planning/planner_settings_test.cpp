#include <gtest/gtest.h>

#include <fstream>

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "planning_test_utils.h"
#include "tracked_planner/common/status.h"
#include "tracked_planner/planning/physics_state_space.h"
#include "tracked_planner/planning/planner_factory.h"

namespace tracked_planner::planning {
namespace {

TEST(PlannerSettings, ShippedYamlIsValid) {
  const PlannerSettings s = test::shippedPlannerSettings();
  EXPECT_NO_THROW(validate(s));
  EXPECT_EQ(s.planner, "kpiece");
}

TEST(PlannerSettings, ImpossibleValuesAreRejected) {
  auto expectBad = [](auto mutate) {
    PlannerSettings s;
    mutate(s);
    EXPECT_THROW(validate(s), Error);
  };
  expectBad([](PlannerSettings& s) { s.planner = "astar"; });
  expectBad([](PlannerSettings& s) { s.controls_per_step = 0; });
  expectBad([](PlannerSettings& s) { s.controls_per_step = 1000000; });
  expectBad([](PlannerSettings& s) { s.time_limit = 0.0; });
  expectBad([](PlannerSettings& s) { s.time_limit = -1.0; });
  expectBad([](PlannerSettings& s) { s.time_limit = std::nan(""); });
  expectBad([](PlannerSettings& s) { s.goal_radius = 0.0; });
  expectBad([](PlannerSettings& s) { s.min_control_steps = 10, s.max_control_steps = 5; });
  expectBad([](PlannerSettings& s) { s.failure_backoff_steps = -1; });
  expectBad([](PlannerSettings& s) { s.workers = 0; });
  expectBad([](PlannerSettings& s) { s.lazy_slack = 1.5; });
  expectBad([](PlannerSettings& s) { s.lazy_slack = std::nan(""); });
  expectBad([](PlannerSettings& s) { s.candidate_batch = 0; });
  expectBad([](PlannerSettings& s) { s.candidates.track_keep_probability = 1.5; });
  expectBad([](PlannerSettings& s) { s.candidates.track_noise = -0.1; });
  expectBad([](PlannerSettings& s) { s.candidates.postures.clear(); });
  expectBad([](PlannerSettings& s) { s.candidates.postures[0][1] = std::nan(""); });
  expectBad([](PlannerSettings& s) { s.candidates.posture_noise = std::nan(""); });
  expectBad([](PlannerSettings& s) { s.candidates.flipper_keep_probability = -0.5; });
  EXPECT_THROW(flipperControlFromString("all"), Error);
  EXPECT_EQ(flipperControlFromString(toString(FlipperControl::kIndependent)),
            FlipperControl::kIndependent);
}

TEST(PlannerSettings, UnknownYamlKeysAreRejected) {
  const std::string path = "/tmp/tracked_planner_planner_settings_test.yaml";
  std::ofstream(path) << "planner:\n  planner: rrt\n  bogus: 3\n";
  EXPECT_THROW(loadPlannerSettings(path), Error);
  std::ofstream(path)
      << "planner:\n  planner: rrt\n  controls_per_step: 4\n  failure_backoff_steps: 3\n";
  const PlannerSettings s = loadPlannerSettings(path);
  EXPECT_EQ(s.planner, "rrt");
  EXPECT_EQ(s.controls_per_step, 4);
  EXPECT_EQ(s.failure_backoff_steps, 3);
  EXPECT_TRUE(s.lazy_candidates);
  std::ofstream(path) << "planner:\n  candidate_evaluation: all\n";
  EXPECT_FALSE(loadPlannerSettings(path).lazy_candidates);
  std::ofstream(path) << "planner:\n  candidate_evaluation: some\n";
  EXPECT_THROW(loadPlannerSettings(path), Error);
}

ompl::control::SpaceInformationPtr tinySpace() {
  auto space = std::make_shared<PhysicsStateSpace>(
      16, Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1)), 0.1);
  auto cspace = std::make_shared<ompl::control::RealVectorControlSpace>(space, 2);
  ompl::base::RealVectorBounds b(2);
  b.setLow(-1);
  b.setHigh(1);
  cspace->setBounds(b);
  return std::make_shared<ompl::control::SpaceInformation>(space, cspace);
}

TEST(PlannerFactory, EveryNameBuildsAndUnknownOnesAreTypedErrors) {
  const auto si = tinySpace();
  for (const auto& name : plannerNames())
    EXPECT_NE(makePlanner(name, si), nullptr) << name;
  try {
    makePlanner("astar", si);
    ADD_FAILURE() << "unknown planner accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), Status::kInvalidInput);
    EXPECT_NE(std::string(e.what()).find("astar"), std::string::npos);
  }
}

TEST(PlannerFactory, ParametersAreSetThroughOmplsParamSet) {
  const auto si = tinySpace();
  const auto planner = makePlanner("kpiece", si, {{"goal_bias", "0.2"}});
  EXPECT_EQ(planner->params().getParam("goal_bias")->getValue(), "0.2");
  EXPECT_THROW(makePlanner("kpiece", si, {{"no_such_param", "1"}}), Error);
  EXPECT_THROW(makePlanner("rrt", si, {{"goal_bias", "not-a-number"}}), Error);
}

}  // namespace
}  // namespace tracked_planner::planning
